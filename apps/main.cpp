// hskel command-line tool. Only argument parsing, rendering of progress/log lines and error reporting live
// here; every algorithm is in the library.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <Eigen/Core>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hskel/core/error.h"
#include "hskel/eval/ground_truth.h"
#include "hskel/eval/run_benchmark.h"
#include "hskel/eval/shared_datasets.h"
#include "hskel/eval/skeleton_metrics.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/io/gltf_animation.h"
#include "hskel/io/read_mesh.h"
#include "hskel/io/write_mesh.h"
#include "hskel/io/write_skeleton.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/skeleton/extract_skeleton.h"
#include "hskel/synth/synthetic_figure.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/peer/mcf_skeleton.h"
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace {

hskel::Reporter make_reporter(bool verbose) {
  hskel::Reporter r;
  r.on_log = [verbose](hskel::LogLevel level, const std::string& m) {
    switch (level) {
      case hskel::LogLevel::debug:
        if (verbose) spdlog::debug(m);
        break;
      case hskel::LogLevel::info:
        spdlog::info(m);
        break;
      case hskel::LogLevel::warning:
        spdlog::warn(m);
        break;
    }
  };
  r.on_progress = [verbose](const std::string& stage, double fraction) {
    if (verbose)
      spdlog::debug("[{}] {:.0f}%", stage, 100.0 * fraction);
    else if (fraction >= 1.0)
      spdlog::info("{}: done", stage);
  };
  return r;
}

// Parses "x,y,z".
Eigen::Vector3d parse_point(const std::string& s) {
  Eigen::Vector3d p;
  char c1 = 0, c2 = 0;
  std::istringstream in(s);
  if (!(in >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',' || !p.allFinite())
    throw hskel::InvalidInput("--source expects X,Y,Z (three comma-separated numbers), got '" + s + "'");
  return p;
}

struct SourceArgs {
  int vertex = -1;
  std::string point;
};

int resolve_source(const hskel::Mesh& mesh, const SourceArgs& s) {
  if (s.vertex >= 0) {
    if (s.vertex >= mesh.num_vertices())
      throw hskel::InvalidInput("--source-vertex " + std::to_string(s.vertex) + " is out of range: the mesh has " +
                                std::to_string(mesh.num_vertices()) + " vertices");
    return s.vertex;
  }
  if (!s.point.empty()) {
    const int v = hskel::ClosestPointQuery(mesh).nearest_vertex(parse_point(s.point));
    spdlog::info("source point {} snapped to vertex {}", s.point, v);
    return v;
  }
  throw hskel::InvalidInput("give a source point: --source-vertex N or --source X,Y,Z");
}

// Writes the harmonic field of one pose: OUT (mesh with per-vertex f, p, H, K and a constraint flag) and
// OUT's stem + ".boundary.ply" (source and extremity points with their values).
void write_harmonic(const std::string& out, const hskel::Mesh& mesh, const hskel::HarmonicFieldResult& r) {
  Eigen::VectorXd constraint = Eigen::VectorXd::Constant(mesh.num_vertices(), -1.0);
  constraint[r.source] = 0.0;
  for (size_t k = 0; k < r.extremities.size(); ++k) constraint[r.extremities[k].vertex] = static_cast<double>(k + 1);
  hskel::write_mesh(out, mesh,
                    {{"f", r.f},
                     {"p", r.poisson},
                     {"mean_curvature", r.operators.mean_curvature},
                     {"gaussian_curvature", r.operators.gaussian_curvature},
                     {"constraint", constraint}});
  const int n = static_cast<int>(r.extremities.size()) + 1;
  Eigen::MatrixX3d P(n, 3);
  Eigen::VectorXd vertex(n), value(n), group(n), geodesic(n);
  P.row(0) = mesh.V().row(r.source);
  vertex[0] = r.source, value[0] = 0.0, group[0] = -1.0, geodesic[0] = 0.0;
  for (int k = 1; k < n; ++k) {
    const auto& e = r.extremities[k - 1];
    P.row(k) = mesh.V().row(e.vertex);
    vertex[k] = e.vertex, value[k] = e.value, group[k] = e.symmetry_group, geodesic[k] = e.geodesic;
  }
  const std::filesystem::path p(out);
  const std::string boundary = (p.parent_path() / (p.stem().string() + ".boundary.ply")).string();
  hskel::write_points_ply(boundary, P, {{"vertex", vertex}, {"value", value}, {"symmetry_group", group},
                                        {"geodesic", geodesic}});
}

void print_harmonic_summary(const hskel::Mesh& mesh, const hskel::HarmonicFieldResult& r) {
  std::printf("  %d vertices, %d faces; source vertex %d\n", mesh.num_vertices(), mesh.num_faces(), r.source);
  std::printf("  %zu extremities (vertex  value  group  geodesic-to-source):\n", r.extremities.size());
  for (const auto& e : r.extremities)
    std::printf("    %7d  %.4f  %d  %.4g\n", e.vertex, e.value, e.symmetry_group, e.geodesic);
  std::printf("  seconds: operators %.4f  poisson %.4f  extremities %.4f  harmonic %.4f  total %.4f\n",
              r.seconds_operators, r.seconds_poisson, r.seconds_extremities, r.seconds_harmonic,
              r.seconds_operators + r.seconds_poisson + r.seconds_extremities + r.seconds_harmonic);
}

// Writes `text` to `path`; throws IoError naming the file when it cannot be written.
void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.flush();
  if (!out) throw hskel::IoError(path + ": cannot write");
}

// Runs `extract` on files already read; prints the one-screen summary and writes DIR.
int run_extract(const std::vector<std::string>& files, const std::vector<hskel::Mesh>& meshes, int source,
                const hskel::ExtractOptions& opts, const std::string& out_dir, double read_seconds,
                const hskel::Reporter& reporter) {
  std::vector<const hskel::Mesh*> ptr;
  for (const auto& m : meshes) ptr.push_back(&m);
  const auto r = hskel::extract_skeleton(ptr, source, opts, reporter);
  std::filesystem::create_directories(out_dir);
  hskel::write_skeleton_json((std::filesystem::path(out_dir) / "skeleton.json").string(), r, files, opts,
                             {{"read", read_seconds}});
  hskel::write_skeleton_inspection(out_dir, r);
  std::printf("skeleton of %zu poses -> %s/skeleton.json\n", files.size(), out_dir.c_str());
  std::printf("  %zu joints, %zu bones, %zu branches; %zu extremities\n", r.joints.size(),
              r.joints.empty() ? 0 : r.joints.size() - 1, r.branches.size(), r.constraints.size());
  for (size_t k = 0; k < r.poses.size(); ++k) {
    const auto& p = r.poses[k];
    std::printf("  pose %2zu: %6d faces, source %6d (%s, error %.3f), Reeb %d nodes/%d key, %d contracted\n", k,
                meshes[k].num_faces(), p.source_vertex, hskel::to_string(p.source_method), p.source_error, p.reeb_nodes,
                p.reeb_key_nodes, p.contracted_branches);
  }
  std::printf("  bone-length spread across poses: %.3g (relative); optimiser: %s, cost %.4g -> %.4g in %d iterations\n",
              r.bone_length_spread, r.fit.converged ? "converged" : "stopped", r.fit.initial_cost, r.fit.final_cost,
              r.fit.iterations);
  std::printf("  seconds: read %.3f  map source %.3f  harmonic %.3f  Reeb graph %.3f  joints %.3f  optimise %.3f  total %.3f\n",
              read_seconds, r.timings.map_source, r.timings.harmonic, r.timings.reeb, r.timings.joints,
              r.timings.optimise, r.timings.total);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hskel: animation skeletons from example poses (He, Xiao, Seah 2009, harmonic 1-forms)"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Print debug lines and progress");

  // info
  auto* info = app.add_subcommand("info", "Read a mesh and report its topology and defects");
  std::string info_in;
  info->add_option("MESH", info_in, "Mesh file (obj, ply, off, stl, gltf, glb, fbx, dae)")->required();

  // harmonic
  auto* harmonic = app.add_subcommand("harmonic", "Harmonic field of one pose (SPEC stages 2-3)");
  std::string h_in, h_out;
  SourceArgs h_source;
  hskel::HarmonicFieldOptions h_opts;
  harmonic->add_option("MESH", h_in, "Input mesh")->required();
  harmonic->add_option("-o,--output", h_out, "Output PLY with per-vertex f (and p, H, K, constraint)")->required();
  harmonic->add_option("--source-vertex", h_source.vertex, "Source vertex index");
  harmonic->add_option("--source", h_source.point, "Source point X,Y,Z (snapped to the nearest vertex)");
  harmonic->add_option("--min-persistence", h_opts.min_persistence, "Relative persistence of an extremity")
      ->capture_default_str();
  harmonic->add_option("--cluster-radius", h_opts.cluster_radius, "Cluster radius / sqrt(area)")->capture_default_str();
  harmonic->add_option("--symmetry-tolerance", h_opts.symmetry_tolerance,
                       "Relative geodesic-distance tolerance for shared boundary values")
      ->capture_default_str();
  harmonic->add_option("--constraint-radius", h_opts.constraint_radius,
                       "Radius of the constraint discs / sqrt(area); 0: single vertices")
      ->capture_default_str();
  harmonic->add_option("--constraint-max-edge", h_opts.constraint_max_edge,
                       "Longest edge near a constraint disc when f is solved / disc radius (finer there); 0: off")
      ->capture_default_str();

  // extract
  auto* extract = app.add_subcommand("extract", "Skeleton from several poses of one character (SPEC stages 1-7)");
  std::vector<std::string> x_in;
  std::string x_out;
  SourceArgs x_source;
  hskel::ExtractOptions x_opts;
  bool x_no_refine = false;
  extract->add_option("POSES", x_in, "Pose meshes, in order (at least 2)")->required()->expected(2, 100000);
  extract->add_option("-o,--output", x_out, "Output directory (skeleton.json and inspection files)")->required();
  extract->add_option("--source-vertex", x_source.vertex, "Source vertex on the reference pose (default: automatic)");
  extract->add_option("--source", x_source.point, "Source point X,Y,Z on the reference pose (snapped to a vertex)");
  extract->add_option("--reference", x_opts.reference, "Index of the reference pose")->capture_default_str();
  extract->add_option("--levels", x_opts.reeb.num_levels, "Uniform isovalues of the Reeb graph")->capture_default_str();
  extract->add_option("--min-persistence", x_opts.constraints.harmonic.min_persistence, "Relative persistence of an extremity")
      ->capture_default_str();
  extract->add_option("--symmetry-tolerance", x_opts.constraints.harmonic.symmetry_tolerance,
                      "With --distance-groups: relative tolerance for symmetric boundary values")
      ->capture_default_str();
  bool x_distance_groups = false;
  extract->add_flag("--distance-groups", x_distance_groups,
                    "Extremities at similar distances from the source share a boundary value (the paper) instead "
                    "of mirror twins only");
  extract->add_option("--twin-distance-tolerance", x_opts.constraints.twin_distance_tolerance,
                      "Mirror twins' distances to the source differ by at most this fraction")
      ->capture_default_str();
  extract->add_option("--constraint-radius", x_opts.constraints.harmonic.constraint_radius,
                      "Radius of the constraint discs / sqrt(area); 0: single vertices")
      ->capture_default_str();
  extract->add_option("--constraint-max-edge", x_opts.constraints.harmonic.constraint_max_edge,
                      "Longest edge near a constraint disc when f is solved / disc radius (finer there); 0: off")
      ->capture_default_str();
  extract->add_option("--joint-threshold", x_opts.detection.threshold, "Fraction of the largest D a joint must reach")
      ->capture_default_str();
  extract->add_option("--suppression", x_opts.detection.suppression, "Smallest distance between joints of a branch / sqrt(area)")
      ->capture_default_str();
  extract->add_option("--end-margin", x_opts.score.end_margin,
                      "No joint within this many local radii of a branch end (its edge tapered, --end-margin-taper)")
      ->capture_default_str();
  extract->add_option("--end-margin-taper", x_opts.score.end_margin_taper,
                      "Half-width of the end margin's tapered edge, local radii; 0: a hard edge")
      ->capture_default_str();
  extract->add_option("--pointed-tip-ratio", x_opts.score.pointed_tip_ratio,
                      "A limb whose tip's radius is under this times its median radius measures its tip margin in "
                      "the median radius; 0: off")
      ->capture_default_str();
  std::string x_curvature_change = "mean";
  extract->add_option("--curvature-change", x_curvature_change,
                      "How D combines the poses' curvature changes: their mean, or the largest (the paper's, but for "
                      "--curvature-outlier-poses)")
      ->check(CLI::IsMember({"mean", "largest"}))
      ->capture_default_str();
  extract->add_option("--curvature-outlier-poses", x_opts.score.curvature_outlier_poses,
                      "With --curvature-change largest, D ignores this many poses' largest curvature changes (0: "
                      "the paper's largest change)")
      ->capture_default_str();
  extract->add_option("--curvature-smoothing", x_opts.score.curvature_smoothing,
                      "D compares the mean curvature smoothed at this scale / sqrt(area); 0: per vertex")
      ->capture_default_str();
  extract->add_option("--mirror-tolerance", x_opts.constraints.mirror_tolerance,
                      "Descriptor difference below which extremities are mirror twins (one boundary value, shared "
                      "joints)")
      ->capture_default_str();
  bool x_no_limb_sections = false;
  extract->add_flag("--no-limb-sections", x_no_limb_sections,
                    "Limbs by the isocurves of f (the paper) instead of sections by distance from their tip");
  extract->add_option("--limb-section-step", x_opts.correspondence.limb_section_step, "Spacing of limb sections / sqrt(area)")
      ->capture_default_str();
  extract->add_option("--limb-saddle-offset", x_opts.correspondence.limb_saddle_offset,
                      "Limb sections start at the loop of f this many level spacings past the split saddle; 0: at "
                      "the first isocurve of f")
      ->capture_default_str();
  extract->add_option("--limb-growth", x_opts.correspondence.limb_growth,
                      "Limb sections go past the split saddle while their radius grows by less than this")
      ->capture_default_str();
  extract->add_option("--junction-merge", x_opts.topology.junction_merge,
                      "Junctions less than this many body radii apart along the body's axis are one joint")
      ->capture_default_str();
  extract->add_option("--kink-reach", x_opts.placement.kink_reach,
                      "A joint moves at most this far (arc length / sqrt(area)) to where its branch bends; 0: off")
      ->capture_default_str();
  extract->add_option("--chain-reach", x_opts.placement.chain_reach,
                      "On a branch with several joints, each moves at most this far (arc length / sqrt(area)) to "
                      "where the whole chain is best cut into straight stretches; 0: they stay")
      ->capture_default_str();
  extract->add_option("--bone-exit-radii", x_opts.placement.bone_exit_radii,
                      "A bone whose limb's centres lie more than this many local radii from it in some pose gets a "
                      "joint between; 0: off")
      ->capture_default_str();
  extract->add_option("--bone-exit-split", x_opts.placement.bone_exit_split_radii,
                      "A bone-exit joint is added only where it brings both new bones within this many radii")
      ->capture_default_str();
  extract->add_option("--bone-exit-bend-range", x_opts.placement.bone_exit_bend_range_degrees,
                      "A bone-exit joint is added only where its bend varies by at least this over the poses, degrees")
      ->capture_default_str();
  extract->add_option("--plateau", x_opts.placement.plateau_fraction,
                      "On a head's or body's branch a joint goes to the centre of the run where the score is "
                      "within this fraction of its maximum; 0: at the maximum")
      ->capture_default_str();
  extract->add_option("--rigid-bend", x_opts.placement.rigid_bend_degrees,
                      "A limb's joint is dropped where the limb's bend there varies by less than this over the "
                      "poses, degrees; 0: off")
      ->capture_default_str();
  extract->add_option("--junction-reach", x_opts.topology.junction_reach,
                      "A junction moves at most this many body radii from its Reeb node to where the axes meet")
      ->capture_default_str();
  extract->add_option("--angle-threshold", x_opts.topology.angle_threshold_degrees, "Angle filter threshold, degrees")
      ->capture_default_str();
  extract->add_option("--lambda", x_opts.refine.fit.lambda, "Weight keeping joints near the Reeb graph")->capture_default_str();
  extract->add_option("--fit-tolerance", x_opts.refine.fit.function_tolerance,
                      "Stage 7 stops when an iteration lowers the cost by less than this fraction")
      ->capture_default_str();
  extract->add_flag("--no-refine", x_no_refine, "Skip the bone-length refinement (stage 7)");
  extract->add_option("--pose-sources", x_opts.source.pose_sources,
                      "Explicit source vertex per pose (one per pose, -1 = map from the reference)")
      ->delimiter(',');

  // eval
  auto* eval = app.add_subcommand("eval", "Score a skeleton.json against a ground-truth TGF rig (CD-J2J, J2B, B2B)");
  std::string v_in, v_tgf, v_json;
  std::vector<std::string> v_tmat;
  double v_tol = 0.05;
  eval->add_option("RESULT", v_in, "skeleton.json, or the directory holding it")->required();
  eval->add_option("--tgf", v_tgf, "Ground-truth skeleton (libigl TGF) in the rest pose")->required();
  eval->add_option("--tmat", v_tmat,
                   "Per pose of the result, its bone transforms (.Tmat), or 'rest' for the rest pose (default: all rest)");
  eval->add_option("--tolerance", v_tol, "Matching tolerance / bbox diagonal, for precision and recall")
      ->capture_default_str();
  eval->add_option("--json", v_json, "Also write the scores to this JSON file");

  // synth
  auto* synth = app.add_subcommand("synth", "Generate a synthetic articulated figure in several poses");
  std::string s_out;
  hskel::SyntheticFigureOptions s_opts;
  synth->add_option("-o,--output", s_out, "Output directory")->required();
  synth->add_option("--poses", s_opts.num_poses, "Number of poses")->capture_default_str();
  synth->add_option("--limbs", s_opts.num_limbs, "Number of limbs (2-4)")->capture_default_str();
  synth->add_option("--bones-per-limb", s_opts.bones_per_limb, "Bones per limb (2-3)")->capture_default_str();
  synth->add_option("--cell-size", s_opts.cell_size, "Meshing cell size (figure height ~1)")->capture_default_str();
  synth->add_option("--max-bend", s_opts.max_bend_degrees, "Largest joint rotation, degrees")->capture_default_str();
  synth->add_option("--seed", s_opts.seed, "Random seed")->capture_default_str();

  // example
  auto* example = app.add_subcommand("example", "Generate the bundled example and run the pipeline on it");
  std::string e_out = "example";
  example->add_option("-o,--output", e_out, "Output directory")->capture_default_str();

  // pose-gltf
  auto* pose_gltf = app.add_subcommand("pose-gltf", "Pose a skinned, animated glTF/GLB by linear blend skinning");
  std::string g_in, g_anim, g_out;
  int g_frames = 8;
  pose_gltf->add_option("FILE", g_in, "Skinned glTF file (.gltf or .glb)")->required();
  pose_gltf->add_option("--animation", g_anim, "Name of the animation to sample")->required();
  pose_gltf->add_option("--frames", g_frames, "Evenly spaced frames over the animation")->capture_default_str();
  pose_gltf->add_option("-o,--output", g_out, "Output directory (pose_NN.obj, skeleton_truth.json)")->required();

  // benchmark
  auto* bench = app.add_subcommand("benchmark",
                                   "The one-run benchmark: remesh every pose of every shared set, extract, score "
                                   "against ground truth and the peer; one markdown table and one JSON file");
  std::string b_data = "../shared/data", b_out = "benchmark-out";
  std::vector<std::string> b_sets;
  hskel::BenchmarkOptions b_opts;
  bench->add_option("--data", b_data, "The shared data folder")->capture_default_str();
  bench->add_option("--sets", b_sets, "Data sets to run (default: every shared set, then 'synthetic')")
      ->delimiter(',');
  bench->add_option("-o,--output", b_out, "Output directory (benchmark.md, benchmark.json)")->capture_default_str();
  bench->add_option("--seed", b_opts.seed, "Seed of the per-pose remeshing edge lengths")->capture_default_str();
  bench->add_option("--edge-jitter", b_opts.edge_jitter, "Relative spread of the per-pose edge lengths")
      ->capture_default_str();
  bench->add_option("--tolerance", b_opts.tolerance, "Matching tolerance / bbox diagonal")->capture_default_str();
  bench->add_option("--keep-remeshed", b_opts.remeshed_dir,
                    "Also write every remeshed pose, and each set's two skeletons (<set>_given.json, "
                    "<set>_remeshed.json), to this directory");

#ifdef HSKEL_HAVE_CGAL
  auto* remesh = app.add_subcommand("remesh", "Isotropic remeshing (CGAL) to give a pose its own triangulation");
  std::string r_in, r_out;
  hskel::IsotropicRemeshOptions r_opts;
  remesh->add_option("IN", r_in, "Input mesh")->required();
  remesh->add_option("OUT", r_out, "Output mesh (.obj or .ply)")->required();
  remesh->add_option("--target-edge-length", r_opts.target_edge_length, "Target edge length (mesh units)");
  remesh->add_option("--relative-edge-length", r_opts.relative_edge_length, "Target edge length / bbox diagonal")
      ->capture_default_str();
  remesh->add_option("--iterations", r_opts.iterations, "Remeshing iterations")->capture_default_str();
  auto* mcf = app.add_subcommand("mcf-skeleton",
                                 "The CGAL mean-curvature-flow skeleton of one mesh (the static-mesh peer), as a "
                                 "skeleton.json that `eval` scores");
  std::string m_in, m_out;
  mcf->add_option("MESH", m_in, "Input mesh (closed)")->required();
  mcf->add_option("-o,--output", m_out, "Output directory")->required();
#endif

  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_mt("hskel"));
  spdlog::set_pattern("%^[%l]%$ %v");
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  const hskel::Reporter reporter = make_reporter(verbose);

  try {
    if (info->parsed()) {
      const hskel::Mesh mesh = hskel::read_mesh(info_in, {}, reporter);
      std::printf("%s: %d vertices, %d faces, %d edges, %d component(s), Euler characteristic %d\n", info_in.c_str(),
                  mesh.num_vertices(), mesh.num_faces(), mesh.num_edges(), mesh.num_components(),
                  mesh.report().euler_characteristic);
      std::printf("  bbox diagonal %.6g, area %.6g, mean edge length %.6g\n", mesh.bbox_diagonal(), mesh.area(),
                  mesh.mean_edge_length());
      for (const auto& line : mesh.report().describe()) std::printf("  %s\n", line.c_str());
    } else if (harmonic->parsed()) {
      const hskel::Mesh mesh = hskel::read_mesh(h_in, {}, reporter);
      const int source = resolve_source(mesh, h_source);
      const auto r = hskel::harmonic_field(mesh, source, h_opts, reporter);
      write_harmonic(h_out, mesh, r);
      std::printf("harmonic field of %s -> %s\n", h_in.c_str(), h_out.c_str());
      print_harmonic_summary(mesh, r);
    } else if (extract->parsed()) {
      if (x_no_refine) x_opts.refine.enabled = false;
      if (x_no_limb_sections) x_opts.correspondence.limb_sections = false;
      if (x_distance_groups) x_opts.constraints.twin_groups = false;
      x_opts.score.curvature_change = x_curvature_change == "largest" ? hskel::CurvatureChange::largest
                                                                : hskel::CurvatureChange::mean;
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<hskel::Mesh> meshes;
      for (const auto& f : x_in) meshes.push_back(hskel::read_mesh(f, {}, reporter));
      const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (x_opts.reference < 0 || x_opts.reference >= static_cast<int>(meshes.size()))
        throw hskel::InvalidInput("--reference " + std::to_string(x_opts.reference) + " is not a pose index");
      const hskel::Mesh& ref = meshes[x_opts.reference];
      // No source given: extract_skeleton chooses one (and says which, and why).
      const int source = x_source.vertex >= 0 || !x_source.point.empty() ? resolve_source(ref, x_source) : -1;
      return run_extract(x_in, meshes, source, x_opts, x_out, read_s, reporter);
    } else if (eval->parsed()) {
      std::filesystem::path p(v_in);
      if (std::filesystem::is_directory(p)) p /= "skeleton.json";
      std::ifstream in(p);
      if (!in) throw hskel::IoError(p.string() + ": cannot open");
      nlohmann::json j;
      try {
        in >> j;
      } catch (const std::exception& e) {
        throw hskel::IoError(p.string() + ": not valid JSON (" + e.what() + ")");
      }
      if (j.value("format", "") != "hskel-skeleton") throw hskel::IoError(p.string() + ": not an hskel skeleton.json");
      const auto files = j.at("poses").get<std::vector<std::string>>();
      const size_t N = files.size();
      if (!v_tmat.empty() && v_tmat.size() != N)
        throw hskel::InvalidInput("--tmat needs one entry per pose of the result (" + std::to_string(N) + ")");
      std::vector<int> parent;
      for (const auto& jt : j.at("joints")) parent.push_back(jt.at("parent").get<int>());
      const hskel::Skeleton rest = hskel::read_tgf(v_tgf);
      std::vector<hskel::Skeleton> pred, truth;
      std::vector<double> diag;
      for (size_t k = 0; k < N; ++k) {
        Eigen::MatrixX3d J(parent.size(), 3);
        for (size_t i = 0; i < parent.size(); ++i) {
          const auto& q = j["joints"][i]["positions"][k];
          J.row(i) << q[0].get<double>(), q[1].get<double>(), q[2].get<double>();
        }
        pred.push_back(hskel::skeleton_from_parents(J, parent));
        hskel::Skeleton t = rest;
        if (!v_tmat.empty() && v_tmat[k] != "rest") t.joints = hskel::posed_joints(rest, hskel::read_tmat(v_tmat[k]));
        truth.push_back(t);
        diag.push_back(hskel::read_mesh(files[k]).bbox_diagonal());
      }
      const hskel::SkeletonScore sc = hskel::score_skeletons(pred, truth, diag, v_tol);
      std::printf("%s: %zu poses, %zu joints (truth %ld)\n", p.string().c_str(), N, parent.size(),
                  static_cast<long>(rest.joints.rows()));
      std::printf("  CD-J2J %.4f  CD-J2B %.4f  CD-B2B %.4f  (fractions of the bbox diagonal)\n", sc.cd_j2j, sc.cd_j2b,
                  sc.cd_b2b);
      std::printf("  CD-J2J by direction: truth -> ours %.4f, ours -> truth %.4f\n", sc.j2j_truth_to_predicted,
                  sc.j2j_predicted_to_truth);
      std::printf("  precision %.3f  recall %.3f  matched error %.4f  (tolerance %.3f)\n", sc.precision, sc.recall,
                  sc.matched_error, v_tol);
      if (!v_json.empty()) {
        write_text(v_json, nlohmann::json{{"result", p.string()},         {"truth", v_tgf},
                                          {"poses", N},                   {"cd_j2j", sc.cd_j2j},
                                          {"cd_j2b", sc.cd_j2b},          {"cd_b2b", sc.cd_b2b},
                                          {"j2j_truth_to_predicted", sc.j2j_truth_to_predicted},
                                          {"j2j_predicted_to_truth", sc.j2j_predicted_to_truth},
                                          {"precision", sc.precision},    {"recall", sc.recall},
                                          {"matched_error", sc.matched_error}, {"tolerance", v_tol}}
                                   .dump(1) +
                               "\n");
      }
    } else if (synth->parsed()) {
      const auto fig = hskel::synthetic_figure(s_opts, reporter);
      hskel::write_synthetic_figure(s_out, fig);
      std::printf("synthetic figure: %zu joints, %zu poses -> %s\n", fig.joint_names.size(), fig.poses.size(),
                  s_out.c_str());
      for (size_t k = 0; k < fig.poses.size(); ++k)
        std::printf("  pose %zu: %d vertices, %d faces, source vertex %d\n", k, fig.poses[k].mesh.num_vertices(),
                    fig.poses[k].mesh.num_faces(), fig.poses[k].source_vertex);
    } else if (example->parsed()) {
      hskel::SyntheticFigureOptions o;
      const auto fig = hskel::synthetic_figure(o, reporter);
      hskel::write_synthetic_figure(e_out, fig);
      std::printf("example: synthetic figure with %zu joints in %zu independently meshed poses -> %s\n",
                  fig.joint_names.size(), fig.poses.size(), e_out.c_str());
      std::vector<std::string> files;
      std::vector<hskel::Mesh> meshes;
      for (size_t k = 0; k < fig.poses.size(); ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "pose_%02zu.obj", k);
        files.push_back((std::filesystem::path(e_out) / name).string());
        meshes.push_back(fig.poses[k].mesh);
      }
      const auto& pose0 = fig.poses[0];
      const auto r = hskel::harmonic_field(pose0.mesh, pose0.source_vertex, {}, reporter);
      write_harmonic((std::filesystem::path(e_out) / "pose_00.harmonic.ply").string(), pose0.mesh, r);
      return run_extract(files, meshes, pose0.source_vertex, {}, (std::filesystem::path(e_out) / "skeleton").string(),
                         0.0, reporter);
    } else if (bench->parsed()) {
      if (b_sets.empty()) {
        b_sets = hskel::shared_dataset_names();
        b_sets.push_back("synthetic");
      }
      const auto t0 = std::chrono::steady_clock::now();
      const auto sets = hskel::load_shared_datasets(b_data, b_sets, reporter);
      hskel::BenchmarkHooks hooks;
#ifdef HSKEL_HAVE_CGAL
      hooks.remesh = [](const hskel::Mesh& m, double edge) {
        hskel::IsotropicRemeshOptions o;
        o.target_edge_length = edge;
        return hskel::isotropic_remesh(m, o);
      };
      hooks.peer = [](const hskel::Mesh& m) { return hskel::mcf_skeleton(m); };
      hooks.peer_name = "CGAL MCF";
#else
      spdlog::warn("built without CGAL: no remeshed runs, no invariance and no peer (rebuild with CGAL)");
#endif
      const auto rows = hskel::run_benchmark(sets, hooks, b_opts, reporter);
      const std::string md = hskel::benchmark_markdown(rows);
      std::filesystem::create_directories(b_out);
      const auto md_path = std::filesystem::path(b_out) / "benchmark.md";
      const auto json_path = std::filesystem::path(b_out) / "benchmark.json";
      write_text(md_path.string(), md);
      write_text(json_path.string(), hskel::benchmark_json(rows, b_opts));
      std::printf("%s\n", md.c_str());
      std::printf("benchmark of %zu data sets in %.1f s -> %s, %s\n", rows.size(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                  md_path.string().c_str(), json_path.string().c_str());
    } else if (pose_gltf->parsed()) {
      const hskel::GltfSkinnedMesh skinned = hskel::read_gltf_skin(g_in);
      const auto frames = hskel::pose_gltf_animation(skinned, g_anim, g_frames);
      const auto files = hskel::write_posed_frames(g_out, skinned, g_anim, frames, reporter);
      std::printf("%s: %zu joints, %zu corners, %ld triangles; animation '%s' -> %zu poses in %s\n", g_in.c_str(),
                  skinned.joint_names.size(), static_cast<size_t>(skinned.rest_vertices.rows()),
                  static_cast<long>(skinned.faces.rows()), g_anim.c_str(), files.size(), g_out.c_str());
      for (size_t k = 0; k < frames.size(); ++k) std::printf("  %s  t = %.4f s\n", files[k].c_str(), frames[k].time);
      std::printf("  ground truth -> %s/skeleton_truth.json\n", g_out.c_str());
    }
#ifdef HSKEL_HAVE_CGAL
    else if (mcf->parsed()) {
      const hskel::Mesh mesh = hskel::read_mesh(m_in, {}, reporter);
      const auto t0 = std::chrono::steady_clock::now();
      const hskel::Skeleton sk = hskel::mcf_skeleton(mesh);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // A breadth-first spanning tree gives every node a parent, so the graph reads as a skeleton.json.
      std::vector<std::vector<int>> adj(sk.joints.rows());
      for (const auto& [a, b] : sk.bones) adj[a].push_back(b), adj[b].push_back(a);
      std::vector<int> parent(sk.joints.rows(), -2);
      for (int r = 0; r < sk.joints.rows(); ++r) {
        if (parent[r] != -2) continue;
        parent[r] = -1;
        std::vector<int> queue{r};
        for (size_t q = 0; q < queue.size(); ++q)
          for (int u : adj[queue[q]])
            if (parent[u] == -2) parent[u] = queue[q], queue.push_back(u);
      }
      nlohmann::json j{{"format", "hskel-skeleton"}, {"version", 1}, {"poses", {m_in}}, {"peer", "cgal-mcf"},
                       {"timings", {{"total", sec}}}};
      j["joints"] = nlohmann::json::array();
      for (int i = 0; i < sk.joints.rows(); ++i)
        j["joints"].push_back({{"name", "node_" + std::to_string(i)},
                               {"parent", parent[i]},
                               {"positions", {{sk.joints(i, 0), sk.joints(i, 1), sk.joints(i, 2)}}}});
      std::filesystem::create_directories(m_out);
      const std::string path = (std::filesystem::path(m_out) / "skeleton.json").string();
      write_text(path, j.dump(1) + "\n");
      std::printf("%s: CGAL mean-curvature-flow skeleton, %ld nodes, %zu edges in %.3f s -> %s\n", m_in.c_str(),
                  static_cast<long>(sk.joints.rows()), sk.bones.size(), sec, path.c_str());
    } else if (remesh->parsed()) {
      const hskel::Mesh mesh = hskel::read_mesh(r_in, {}, reporter);
      const auto t0 = std::chrono::steady_clock::now();
      const hskel::Mesh out = hskel::isotropic_remesh(mesh, r_opts, reporter);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      hskel::write_mesh(r_out, out);
      std::printf("%s (%d vertices, %d faces) -> %s (%d vertices, %d faces) in %.3f s\n", r_in.c_str(),
                  mesh.num_vertices(), mesh.num_faces(), r_out.c_str(), out.num_vertices(), out.num_faces(), s);
    }
#endif
  } catch (const hskel::Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("unexpected error: {}", e.what());
    return 2;
  }
  return 0;
}
