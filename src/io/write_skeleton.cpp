#include "hskel/io/write_skeleton.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "extract_options_json.h"
#include "hskel/core/error.h"
#include "hskel/io/write_polylines.h"

namespace hskel {
namespace {

nlohmann::json point(const Eigen::Vector3d& p) { return nlohmann::json::array({p.x(), p.y(), p.z()}); }

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) throw IoError(path + ": cannot open for writing");
  out << j.dump(1) << "\n";
  if (!out) throw IoError(path + ": write failed");
}

std::string indexed(const std::string& dir, const char* stem, size_t k) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%02zu.obj", stem, k);
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

void write_skeleton_json(const std::string& path, const ExtractResult& r,
                         const std::vector<std::string>& pose_files, const ExtractOptions& o,
                         const std::vector<std::pair<std::string, double>>& extra_timings) {
  using nlohmann::json;
  const size_t N = r.positions.size();
  json j;
  j["format"] = "hskel-skeleton";
  j["version"] = 1;
  j["poses"] = pose_files;
  j["reference"] = o.reference;
  json joints = json::array();
  for (size_t i = 0; i < r.joints.size(); ++i) {
    json ji;
    ji["name"] = r.joints[i].name;
    ji["parent"] = r.joints[i].parent;
    ji["kind"] = to_string(r.joints[i].kind);
    ji["branch"] = r.joints[i].branch;
    ji["isovalue"] = r.joints[i].isovalue;
    json pos = json::array(), init = json::array();
    for (size_t k = 0; k < N; ++k) {
      pos.push_back(point(r.positions[k].row(i).transpose()));
      init.push_back(point(r.initial_positions[k].row(i).transpose()));
    }
    ji["positions"] = pos;
    ji["initial_positions"] = init;
    joints.push_back(ji);
  }
  j["joints"] = joints;
  json bones = json::array();
  for (size_t i = 0; i < r.joints.size(); ++i)
    if (r.joints[i].parent >= 0)
      bones.push_back(
          {{"parent", r.joints[i].parent}, {"child", static_cast<int>(i)}, {"length", r.bone_length[i]}});
  j["bones"] = bones;
  json src = json::array();
  for (size_t k = 0; k < r.poses.size(); ++k) {
    const PoseReport& p = r.poses[k];
    src.push_back(
        {{"vertex", p.source_vertex}, {"method", to_string(p.source_method)}, {"descriptor_error", p.source_error}});
  }
  j["source"] = {{"reference_vertex", r.poses[o.reference].source_vertex}, {"per_pose", src}};
  if (!r.source_choice.empty()) j["source"]["automatic"] = r.source_choice;
  json boundary = json::array();
  for (size_t i = 0; i < r.constraints.size(); ++i) {
    const Extremity& e = r.constraints[i];
    json per_pose = json::array();
    for (const auto& p : r.poses) per_pose.push_back(p.extremity_vertices[i]);
    boundary.push_back({{"reference_vertex", e.vertex},
                        {"value", e.value},
                        {"poisson", e.poisson},
                        {"persistence", e.persistence},
                        {"symmetry_group", e.symmetry_group},
                        {"geodesic_to_source", e.geodesic},
                        {"per_pose_vertices", per_pose}});
  }
  j["boundary"] = boundary;
  json branches = json::array();
  for (size_t b = 0; b < r.branches.size(); ++b) {
    json profile = json::array();
    if (b < r.branch_profile.size())
      for (const auto& ps : r.branch_profile[b])
        profile.push_back({{"isovalue", ps.isovalue}, {"arc", ps.arc}, {"D", ps.D}, {"A", ps.A}, {"score", ps.score}, {"center", point(ps.center)}});
    branches.push_back({{"leaves", r.branches[b]}, {"parent", r.branch_parent[b]}, {"profile", profile}});
  }
  j["branches"] = branches;
  json poses = json::array();
  for (const auto& p : r.poses)
    poses.push_back({{"reeb_nodes", p.reeb_nodes},
                     {"reeb_key_nodes", p.reeb_key_nodes},
                     {"reeb_loops", p.reeb_loops},
                     {"contracted_branches", p.contracted_branches},
                     {"excluded_vertices", p.excluded_vertices},
                     {"extremity_mismatch", p.extremity_mismatch}});
  j["pose_reports"] = poses;
  json t = {{"map_source", r.timings.map_source}, {"harmonic", r.timings.harmonic},
            {"reeb_graph", r.timings.reeb},       {"joints", r.timings.joints},
            {"optimise", r.timings.optimise},     {"total", r.timings.total}};
  for (const auto& [name, s] : extra_timings) t[name] = s;
  j["timings"] = t;
  j["solver"] = {{"refined", o.refine.enabled},
                 {"initial_cost", r.fit.initial_cost},
                 {"final_cost", r.fit.final_cost},
                 {"iterations", r.fit.iterations},
                 {"converged", r.fit.converged},
                 {"message", r.fit.solver_message},
                 {"bone_length_spread", r.bone_length_spread}};
  j["options"] = io_detail::extract_options_json(o);
  write_json(path, j);
}

std::vector<int> spanning_tree_parents(int num_nodes, const std::vector<std::pair<int, int>>& edges) {
  std::vector<std::vector<int>> adjacent(num_nodes);
  for (const auto& [a, b] : edges) {
    if (a < 0 || b < 0 || a >= num_nodes || b >= num_nodes)
      throw InvalidInput("spanning_tree_parents: edge (" + std::to_string(a) + ", " + std::to_string(b) +
                         ") is out of range for " + std::to_string(num_nodes) + " nodes");
    adjacent[a].push_back(b), adjacent[b].push_back(a);
  }
  constexpr int kUnseen = -2;
  std::vector<int> parent(num_nodes, kUnseen);
  for (int root = 0; root < num_nodes; ++root) {
    if (parent[root] != kUnseen) continue;
    parent[root] = -1;
    std::vector<int> queue{root};
    for (size_t q = 0; q < queue.size(); ++q)
      for (int u : adjacent[queue[q]])
        if (parent[u] == kUnseen) parent[u] = queue[q], queue.push_back(u);
  }
  return parent;
}

void write_graph_skeleton_json(const std::string& path, const std::string& mesh_file,
                               const Eigen::MatrixX3d& nodes, const std::vector<std::pair<int, int>>& edges,
                               const std::string& peer, double seconds) {
  using nlohmann::json;
  const std::vector<int> parent = spanning_tree_parents(static_cast<int>(nodes.rows()), edges);
  json j{{"format", "hskel-skeleton"}, {"version", 1}, {"poses", {mesh_file}}, {"peer", peer},
         {"timings", {{"total", seconds}}}};
  j["joints"] = json::array();
  for (int i = 0; i < nodes.rows(); ++i)
    j["joints"].push_back({{"name", "node_" + std::to_string(i)},
                           {"parent", parent[i]},
                           {"positions", {point(nodes.row(i).transpose())}}});
  write_json(path, j);
}

void write_skeleton_inspection(const std::string& dir, const ExtractResult& r) {
  for (size_t k = 0; k < r.reeb.size(); ++k) {
    const ReebGraph& g = r.reeb[k];
    Eigen::MatrixX3d nodes(g.nodes.size(), 3);
    for (size_t n = 0; n < g.nodes.size(); ++n) {
      const ReebNode& node = g.nodes[n];
      nodes.row(n) = node.kind == ReebNodeKind::isocurve
                         ? g.levels[node.level].curves[node.curve].center.transpose()
                         : node.position.transpose();
    }
    std::vector<std::pair<int, int>> arcs;
    for (const auto& a : g.arcs) arcs.emplace_back(a.lower, a.upper);
    write_graph_obj(indexed(dir, "reeb_graph", k), nodes, arcs);
    std::vector<Polyline> curves;
    for (const auto& level : g.levels)
      for (const auto& c : level.curves) curves.push_back({c.points, c.closed});
    write_polylines_obj(indexed(dir, "isocurves", k), curves);
    std::vector<std::pair<int, int>> bones;
    for (size_t j = 0; j < r.joints.size(); ++j)
      if (r.joints[j].parent >= 0) bones.emplace_back(r.joints[j].parent, static_cast<int>(j));
    write_graph_obj(indexed(dir, "skeleton", k), r.positions[k], bones);
  }
}

}  // namespace hskel
