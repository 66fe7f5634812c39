// skeleton.json read back: what write_skeleton_json and write_graph_skeleton_json write reads back as written
// (every option field included), and every malformed file is an IoError naming the file and the field.
#include "hskel/io/read_skeleton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "hskel/core/error.h"
#include "hskel/io/write_skeleton.h"
#include "test_support.h"

namespace hskel {
namespace {

// A result of 3 joints (root -> joint -> tip) in 2 poses, as extract_skeleton would return it.
ExtractResult small_result() {
  ExtractResult r;
  r.joints = {{"root", -1, JointKind::root, 0, 0.0},
              {"knee", 0, JointKind::joint, 1, 0.5},
              {"tip_0", 1, JointKind::tip, 1, 1.0}};
  for (int k = 0; k < 2; ++k) {
    Eigen::MatrixX3d P(3, 3);
    P << 0, 0, 0, 0.1 * k, 1, 0.25, 1.0 / 3.0, 2, -1e-7;
    r.positions.push_back(P);
    r.initial_positions.push_back(P.array() + 0.01 * (k + 1));
  }
  r.bone_length = Eigen::Vector3d(0.0, 1.0, 1.25);
  Extremity e;
  e.vertex = 7, e.value = 1.0, e.symmetry_group = 0;
  r.constraints = {e};
  r.branches = {{0}};
  r.branch_parent = {-1};
  PoseReport p0, p1;
  p0.source_vertex = 3, p0.source_method = SourceMethod::automatic, p0.extremity_vertices = {7};
  p1.source_vertex = 11, p1.source_method = SourceMethod::descriptor_other_side, p1.source_error = 0.0125;
  p1.extremity_vertices = {9};
  r.poses = {p0, p1};
  r.source_choice = "the tip of the longest protrusion";
  r.timings.harmonic = 0.5, r.timings.total = 1.5;
  return r;
}

// Every field of ExtractOptions away from its default (and from paper()).
ExtractOptions every_field_changed() {
  ExtractOptions o;
  o.reference = 1;
  o.threads = 3;
  o.source.pose_sources = {-1, 4};
  auto& m = o.source.map;
  m.farthest_samples = 7, m.tip_persistence = 0.05, m.quantiles = 20, m.tip_snap = 0.02,
  m.pair_tolerance = 0.07, m.tip_cluster_radius = 0.07;
  m.head_radius = 0.12, m.pair_bulk_tolerance = 0.3, m.retry_samples = 9, m.midline_tolerance = 0.11;
  m.end_radius = 2.5, m.bulk_radii = {0.25, 1.0}, m.refine_samples = 8, m.refine_radius = 0.04;
  m.candidate_samples = 5, m.candidate_fit_ratio = 3.5;
  o.source.correct_side = false, o.source.retry = false;
  auto& h = o.constraints.harmonic;
  h.min_persistence = 0.006, h.cluster_radius = 0.2, h.symmetry_tolerance = 0.04, h.constraint_radius = 0.02;
  h.constraint_max_edge = 0.4, h.geodesic.t_factor = 1.5, h.geodesic.own_poisson_solver = false;
  h.geodesic.solver.backend = SolverBackend::cholmod, h.geodesic.solver.cholmod_min_size = 1000;
  h.geodesic.solver.singular_pivot_tolerance = 1e-10;
  h.solver.backend = SolverBackend::simplicial_ldlt, h.solver.cholmod_min_size = 2000;
  h.solver.singular_pivot_tolerance = 1e-11;
  o.constraints.max_extremity_mismatch = 0.4, o.constraints.twin_groups = false;
  o.constraints.mirror_tolerance = 0.06, o.constraints.twin_distance_tolerance = 0.2;
  o.reeb.num_levels = 150, o.reeb.include_critical_levels = false, o.reeb.critical_level_offset = 2e-3;
  auto& c = o.correspondence;
  c.curvature_window = 3, c.limb_sections = false, c.limb_section_step = 0.005, c.limb_saddle_offset = 2.0;
  c.limb_growth = 0.3;
  auto& s = o.score;
  s.curvature_change = CurvatureChange::largest, s.curvature_outlier_poses = 2, s.curvature_smoothing = 0.02;
  s.smoothing = 0.01, s.articulation_weight = 0.5, s.articulation_window = 2.5,
  s.articulation_tip_window = 0.5;
  s.articulation_scale_degrees = 45.0, s.end_margin = 1.25, s.end_margin_taper = 0.5,
  s.pointed_tip_ratio = 0.3;
  o.detection.suppression = 0.09, o.detection.threshold = 0.35;
  auto& p = o.placement;
  p.plateau_fraction = 0.3, p.kink_reach = 0.03, p.chain_reach = 0.05, p.bone_exit_radii = 1.2;
  p.bone_exit_split_radii = 0.6, p.bone_exit_bend_range_degrees = 12.0, p.rigid_bend_degrees = 7.0;
  auto& t = o.topology;
  t.branch_root_joints = false, t.junction_merge = 1.5, t.junction_reach = 0.5,
  t.angle_threshold_degrees = 150.0;
  o.refine.enabled = false;
  auto& f = o.refine.fit;
  f.lambda = 5.0, f.max_iterations = 50, f.function_tolerance = 1e-5, f.max_points_per_curve = 8;
  f.max_curves_per_bone = 10, f.num_threads = 4;
  return o;
}

TEST(ReadSkeleton, ReadsBackWhatTheWriterWrote) {
  const test::TempDir dir("hskel_read_skeleton");
  const ExtractResult r = small_result();
  const ExtractOptions o = every_field_changed();
  ASSERT_TRUE(o.is_valid(nullptr));
  const std::vector<std::string> files{"a.obj", "b.obj"};
  write_skeleton_json(dir.file("skeleton.json"), r, files, o, {{"read", 0.25}});

  const SkeletonFile s = read_skeleton_json(dir.path);  // the directory holding it
  EXPECT_EQ(s.path, dir.file("skeleton.json"));
  EXPECT_EQ(s.version, 1);
  EXPECT_EQ(s.poses, files);
  EXPECT_EQ(s.reference, 1);
  EXPECT_TRUE(s.peer.empty());
  ASSERT_EQ(s.joints.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s.joints[i].name, r.joints[i].name);
    EXPECT_EQ(s.joints[i].parent, r.joints[i].parent);
    EXPECT_EQ(s.joints[i].kind, r.joints[i].kind);
    EXPECT_EQ(s.joints[i].branch, r.joints[i].branch);
    EXPECT_EQ(s.joints[i].isovalue, r.joints[i].isovalue);
  }
  ASSERT_EQ(s.positions.size(), 2u);
  ASSERT_EQ(s.initial_positions.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(s.positions[k], r.positions[k]);
    EXPECT_EQ(s.initial_positions[k], r.initial_positions[k]);
  }
  EXPECT_EQ(s.bone_length, r.bone_length);
  ASSERT_EQ(s.sources.size(), 2u);
  EXPECT_EQ(s.sources[0].vertex, 3);
  EXPECT_EQ(s.sources[0].method, SourceMethod::automatic);
  EXPECT_EQ(s.sources[1].vertex, 11);
  EXPECT_EQ(s.sources[1].method, SourceMethod::descriptor_other_side);
  EXPECT_EQ(s.sources[1].descriptor_error, 0.0125);
  EXPECT_EQ(s.source_choice, r.source_choice);
  const auto read_s =
      std::find_if(s.timings.begin(), s.timings.end(), [](const auto& t) { return t.first == "read"; });
  ASSERT_NE(read_s, s.timings.end());
  EXPECT_EQ(read_s->second, 0.25);
  ASSERT_TRUE(s.options.has_value());
  test::expect_same_options(*s.options, o);

  // The defaults and the paper's method read back as themselves too.
  for (const ExtractOptions& x : {ExtractOptions{}, ExtractOptions::paper()}) {
    ExtractResult one = small_result();
    write_skeleton_json(dir.file("x.json"), one, files, x);
    const SkeletonFile y = read_skeleton_json(dir.file("x.json"));
    ASSERT_TRUE(y.options.has_value());
    test::expect_same_options(*y.options, x);
  }
}

TEST(ReadSkeleton, OptionsAreGroupedAsExtractOptions) {
  const test::TempDir dir("hskel_read_skeleton");
  write_skeleton_json(dir.file("s.json"), small_result(), {"a.obj", "b.obj"}, every_field_changed());
  std::ifstream in(dir.file("s.json"));
  const auto j = nlohmann::json::parse(in);
  const auto& o = j.at("options");
  EXPECT_EQ(o.at("reference"), 1);
  EXPECT_EQ(o.at("threads"), 3);
  EXPECT_EQ(o.at("source").at("map").at("bulk_radii").size(), 2u);
  EXPECT_EQ(o.at("constraints").at("harmonic").at("geodesic").at("solver").at("backend"), "cholmod");
  EXPECT_EQ(o.at("reeb").at("num_levels"), 150);
  EXPECT_EQ(o.at("score").at("curvature_change"), "largest");
  EXPECT_EQ(o.at("refine").at("enabled"), false);
  EXPECT_EQ(o.at("refine").at("fit").at("lambda"), 5.0);
  for (const char* group : {"source", "constraints", "reeb", "correspondence", "score", "detection",
                            "placement", "topology", "refine"})
    EXPECT_TRUE(o.at(group).is_object()) << group;
  EXPECT_EQ(o.size(), 12u);  // reference, threads, keep_geometry and the nine groups
}

TEST(ReadSkeleton, GraphSkeletonOfAPeer) {
  const test::TempDir dir("hskel_read_skeleton");
  Eigen::MatrixX3d nodes(4, 3);
  nodes << 0, 0, 0, 1, 0, 0, 2, 0, 0, 5, 5, 5;
  write_graph_skeleton_json(dir.file("skeleton.json"), "mesh.off", nodes, {{1, 2}, {0, 1}}, "cgal-mcf", 0.5);
  const SkeletonFile s = read_skeleton_json(dir.file("skeleton.json"));
  EXPECT_EQ(s.peer, "cgal-mcf");
  EXPECT_EQ(s.poses, std::vector<std::string>{"mesh.off"});
  ASSERT_EQ(s.joints.size(), 4u);
  EXPECT_EQ(s.joints[2].name, "node_2");
  EXPECT_EQ(s.joints[0].parent, -1);
  EXPECT_EQ(s.joints[1].parent, 0);
  EXPECT_EQ(s.joints[2].parent, 1);
  EXPECT_EQ(s.joints[3].parent, -1);  // a component of its own
  EXPECT_EQ(s.joints[3].kind, JointKind::joint);
  ASSERT_EQ(s.positions.size(), 1u);
  EXPECT_EQ(s.positions[0], nodes);
  EXPECT_TRUE(s.initial_positions.empty());
  EXPECT_EQ(s.bone_length.size(), 0);
  EXPECT_TRUE(s.sources.empty());
  EXPECT_FALSE(s.options.has_value());
  ASSERT_EQ(s.timings.size(), 1u);
  EXPECT_EQ(s.timings[0].second, 0.5);
}

// Writes the valid file, changed by `edit`, and returns the message of the IoError reading it throws ("" when
// it reads).
template <class Edit>
std::string read_error(const test::TempDir& dir, Edit edit) {
  write_skeleton_json(dir.file("good.json"), small_result(), {"a.obj", "b.obj"}, {});
  std::ifstream in(dir.file("good.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  edit(j);
  std::ofstream(dir.file("bad.json")) << j.dump();
  try {
    read_skeleton_json(dir.file("bad.json"));
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadSkeleton, MalformedFilesNameTheFileAndTheField) {
  const test::TempDir dir("hskel_read_skeleton");
  const std::string bad = dir.file("bad.json");
  EXPECT_EQ(read_error(dir, [](nlohmann::json&) {}), "");

  auto expect = [&](const std::string& message, auto edit) {
    EXPECT_EQ(read_error(dir, edit), bad + ": " + message);
  };
  using nlohmann::json;
  expect("format: 'other', not 'hskel-skeleton'", [](json& j) { j["format"] = "other"; });
  expect("version: 2: this reader reads version 1", [](json& j) { j["version"] = 2; });
  expect("joints: missing", [](json& j) { j.erase("joints"); });
  expect("poses[1]: expected a string, got number", [](json& j) { j["poses"][1] = 3; });
  expect("joints[1].parent: expected an integer, got string",
         [](json& j) { j["joints"][1]["parent"] = "0"; });
  expect("joints[1].parent: expected an integer, got number",
         [](json& j) { j["joints"][1]["parent"] = 0.5; });
  expect("joints[2].name: missing", [](json& j) { j["joints"][2].erase("name"); });
  expect("joints[2].positions: 1 positions for 2 poses",
         [](json& j) { j["joints"][2]["positions"].erase(1); });
  expect("joints[0].positions[1]: 2 entries where 3 are expected",
         [](json& j) { j["joints"][0]["positions"][1].erase(2); });
  expect("joints[0].positions[1][2]: expected a number, got null",
         [](json& j) { j["joints"][0]["positions"][1][2] = nullptr; });
  expect("joints[1].parent: 3 is not another joint's index (0 to 2) or -1",
         [](json& j) { j["joints"][1]["parent"] = 3; });
  expect("joints[1].parent: 1 is not another joint's index (0 to 2) or -1",
         [](json& j) { j["joints"][1]["parent"] = 1; });
  expect("joints[0].parent: the parents of this joint form a cycle",
         [](json& j) { j["joints"][0]["parent"] = 2; });
  expect("joints[1].kind: unknown value 'elbow'", [](json& j) { j["joints"][1]["kind"] = "elbow"; });
  expect("joints[1].initial_positions: present here but not on joint 0: every joint has them or none",
         [](json& j) { j["joints"][0].erase("initial_positions"); });
  expect("reference: 2 is not a pose index", [](json& j) { j["reference"] = 2; });
  expect("bones[0].parent: 1 is not the parent of joint 1 (0)", [](json& j) { j["bones"][0]["parent"] = 1; });
  expect("bones: no bone to joint 2", [](json& j) { j["bones"].erase(1); });
  expect("source.per_pose: 1 entries where 2 are expected",
         [](json& j) { j["source"]["per_pose"].erase(0); });
  expect("source.per_pose[0].method: unknown value 'guessed'",
         [](json& j) { j["source"]["per_pose"][0]["method"] = "guessed"; });
  expect("options.reeb.num_levels: missing", [](json& j) { j["options"]["reeb"].erase("num_levels"); });
  expect("options.score.end_margin: expected a number, got string",
         [](json& j) { j["options"]["score"]["end_margin"] = "1.5"; });
  expect("options.score.curvature_change: unknown value 'median' (one of mean, largest)",
         [](json& j) { j["options"]["score"]["curvature_change"] = "median"; });
  expect("options.refine: expected an object, got array",
         [](json& j) { j["options"]["refine"] = json::array(); });

  std::ofstream(dir.file("text.json")) << "{ not json";
  EXPECT_THROW(read_skeleton_json(dir.file("text.json")), IoError);
  EXPECT_THROW(read_skeleton_json(dir.file("missing.json")), IoError);
}

// Files written before the options were grouped keep reading, without their options.
TEST(ReadSkeleton, UngroupedOptionsAreNotRead) {
  const test::TempDir dir("hskel_read_skeleton");
  const std::string message = read_error(dir, [](nlohmann::json& j) {
    j["options"] = {{"levels", 200}, {"lambda", 10.0}};
  });
  EXPECT_EQ(message, "");
  EXPECT_FALSE(read_skeleton_json(dir.file("bad.json")).options.has_value());
}

}  // namespace
}  // namespace hskel
