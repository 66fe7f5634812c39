// The benchmark protocol (issue 4 item 3), including the quick smoke version of the full run that is part of
// the default test run: the synthetic figure through the whole protocol (remeshed by CGAL when the optional
// target is built), scored against its known joints.
#include "hskel/eval/run_benchmark.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hskel/core/error.h"
#include "hskel/eval/shared_datasets.h"
#include "hskel/mesh/icosphere.h"
#include "test_support.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/peer/mcf_skeleton.h"
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel {
namespace {

SyntheticFigureOptions small_figure() {
  SyntheticFigureOptions o;
  o.num_poses = 3;
  o.cell_size = 0.04;
  return o;
}

const BenchmarkDataset& small_synthetic() {
  static const BenchmarkDataset d = synthetic_dataset(small_figure());
  return d;
}

TEST(RunBenchmark, SmokeRunOnTheSyntheticFigure) {
  const BenchmarkDataset& d = small_synthetic();
  ASSERT_EQ(d.poses.size(), 3u);
  ASSERT_EQ(d.truth.size(), 3u);
  BenchmarkHooks hooks;
#ifdef HSKEL_HAVE_CGAL
  hooks.remesh = [](const Mesh& m, double edge) {
    IsotropicRemeshOptions o;
    o.target_edge_length = edge;
    return isotropic_remesh(m, o);
  };
  hooks.peer = [](const Mesh& m) { return mcf_skeleton(m); };
  hooks.peer_name = "CGAL MCF";
#endif
  int progress_calls = 0;
  double last_fraction = -1.0;
  Reporter rep;
  rep.on_progress = [&](const std::string& stage, double f) {
    if (stage == "benchmark") ++progress_calls, last_fraction = f;
  };
  const auto rows = run_benchmark({d}, hooks, {}, rep);
  ASSERT_EQ(rows.size(), 1u);
  const BenchmarkRow& r = rows[0];
  EXPECT_EQ(r.name, "synthetic");
  EXPECT_EQ(r.truth_joints, d.truth[0].joints.rows());
  EXPECT_GE(progress_calls, 2);
  EXPECT_EQ(last_fraction, 1.0);

  ASSERT_TRUE(r.given.ran) << r.given.error;
  EXPECT_TRUE(r.given.scored);
  EXPECT_EQ(r.given.poses, 3);
  EXPECT_GT(r.given.joints, 5);
  EXPECT_LT(r.given.length_spread, 1e-6);
  EXPECT_GT(r.given.timings.total, 0.0);
  EXPECT_LE(r.given.timings.harmonic + r.given.timings.reeb + r.given.timings.optimise, r.given.timings.total * 1.01);
  // A real skeleton of the figure: close to its known joints (the full issue-3 targets are tested in
  // tests/skeleton; this guards the protocol's scoring, e.g. joints compared in the wrong pose).
  EXPECT_LT(r.given.score.cd_j2j, 0.08);
  EXPECT_GT(r.given.score.recall, 0.4);
  EXPECT_FALSE(r.rig.ran);  // the synthetic poses share no triangulation: no true correspondence

#ifdef HSKEL_HAVE_CGAL
  ASSERT_TRUE(r.remeshed.ran) << r.remeshed.error;
  EXPECT_TRUE(r.remeshed.scored);
  EXPECT_NE(r.remeshed.faces, r.given.faces);  // every pose has its own triangulation
  EXPECT_GT(r.remesh_seconds, 0.0);
  EXPECT_LT(r.remeshed.score.cd_j2j, 0.08);
  ASSERT_TRUE(std::isfinite(r.invariance_cd_j2j));
  EXPECT_LT(r.invariance_cd_j2j, 0.05);
  // The head tip's source, found again on every remeshed pose (the synthetic figure's poses as given have their own
  // grids, so their sources are mapped as well).
  ASSERT_TRUE(std::isfinite(r.source_error_mean));
  EXPECT_LE(r.source_error_mean, r.source_error_max);
  EXPECT_LT(r.source_error_max, 0.05);
  ASSERT_TRUE(r.peer.ran) << r.peer.error;
  EXPECT_TRUE(r.peer.scored);
  EXPECT_GT(r.peer.joints, 10);
  EXPECT_LT(r.peer.score.cd_j2j, 0.08);
  // The paper's method on the same remeshed poses, scored as the others.
  ASSERT_TRUE(r.paper.ran) << r.paper.error;
  EXPECT_TRUE(r.paper.scored);
  EXPECT_EQ(r.paper.poses, 3);
  EXPECT_EQ(r.paper.faces, r.remeshed.faces);
  EXPECT_GT(r.paper.joints, 5);
  EXPECT_GT(r.paper.timings.total, 0.0);
  EXPECT_LT(r.paper.length_spread, 1e-6);
#else
  EXPECT_FALSE(r.remeshed.ran);
  EXPECT_FALSE(r.paper.ran);
  EXPECT_TRUE(std::isnan(r.invariance_cd_j2j));
  EXPECT_TRUE(std::isnan(r.source_error_mean));
#endif
  EXPECT_EQ(r.wrong_sides, -1);  // the figure's poses are meshed on their own grids: no shared vertex index

  const std::string md = benchmark_markdown(rows);
  EXPECT_NE(md.find("| data set | method | poses |"), std::string::npos);
  EXPECT_NE(md.find("| synthetic | hskel (as given) | 3 |"), std::string::npos);
  const auto j = nlohmann::json::parse(benchmark_json(rows, {}));
  EXPECT_EQ(j.at("format"), "hskel-benchmark");
  ASSERT_EQ(j.at("rows").size(), 1u);
  const auto& jr = j["rows"][0];
  EXPECT_EQ(jr.at("name"), "synthetic");
  EXPECT_FALSE(jr.at("rig").at("ran").get<bool>());
  EXPECT_TRUE(jr.at("source_error").at("mean").is_null() || jr.at("source_error").at("mean").is_number());
  EXPECT_TRUE(jr.at("paper_seconds").is_null());
  EXPECT_NEAR(jr["given"]["score"]["cd_j2j"].get<double>(), r.given.score.cd_j2j, 1e-12);
  // CD-J2J is the mean of its two directions, both written out.
  EXPECT_NEAR(0.5 * (jr["given"]["score"]["j2j_truth_to_predicted"].get<double>() +
                     jr["given"]["score"]["j2j_predicted_to_truth"].get<double>()),
              r.given.score.cd_j2j, 1e-12);
  EXPECT_EQ(jr["given"]["joints"].get<int>(), r.given.joints);
  // Every row of the table has as many cells as its header.
  std::istringstream lines(md);
  std::string line;
  long header_bars = -1;
  int table_lines = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] != '|') continue;
    ++table_lines;
    const long bars = std::count(line.begin(), line.end(), '|');
    if (header_bars < 0) header_bars = bars;
    EXPECT_EQ(bars, header_bars) << line;
  }
  EXPECT_GT(header_bars, 20);
#ifdef HSKEL_HAVE_CGAL
  EXPECT_EQ(table_lines, 2 + 4);  // header, rule; remeshed, paper, as given, peer
  EXPECT_NE(md.find("| synthetic | hskel-paper (remeshed) | 3 |"), std::string::npos);
  EXPECT_LT(md.find("| synthetic | hskel (remeshed) |"), md.find("| synthetic | hskel-paper (remeshed) |"));
  EXPECT_NEAR(jr["source_error"]["max"].get<double>(), r.source_error_max, 1e-12);
  ASSERT_TRUE(jr.at("paper").at("ran").get<bool>());
  EXPECT_EQ(jr["paper"]["joints"].get<int>(), r.paper.joints);
  EXPECT_NEAR(jr["paper"]["score"]["cd_j2j"].get<double>(), r.paper.score.cd_j2j, 1e-12);
#else
  EXPECT_EQ(table_lines, 2 + 1);  // header, rule; as given
  EXPECT_EQ(md.find("hskel-paper"), std::string::npos);
  EXPECT_FALSE(jr.at("paper").at("ran").get<bool>());
#endif
}

#ifdef HSKEL_HAVE_CGAL
// Left and right are checked where the given poses share one triangulation: a turned copy of a pose, each
// remeshed on its own, keeps every extremity on its limb.
TEST(RunBenchmark, SidesCheckedOnASharedTriangulation) {
  const Mesh& m = small_synthetic().poses[0];
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  BenchmarkHooks hooks;
  hooks.remesh = [](const Mesh& x, double edge) {
    IsotropicRemeshOptions o;
    o.target_edge_length = edge;
    return isotropic_remesh(x, o);
  };
  BenchmarkDataset turned;
  turned.name = "turned";
  turned.poses = {m, Mesh(m.V() * turn.transpose(), m.F())};
  turned.source_vertex = small_synthetic().source_vertex;
  const auto rows = run_benchmark({turned}, hooks);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_TRUE(rows[0].remeshed.ran) << rows[0].remeshed.error;
  EXPECT_GE(rows[0].side_checks, 4);  // one per extremity: the limbs' four tips at least
  EXPECT_EQ(rows[0].wrong_sides, 0);
  // Each pose's source against the same pose's as given (pose 1's is turned far from pose 0's).
  EXPECT_LT(rows[0].source_error_max, 0.05);
  const auto j = nlohmann::json::parse(benchmark_json(rows, {}));
  EXPECT_EQ(j["rows"][0]["wrong_sides"].get<int>(), 0);
  EXPECT_NE(benchmark_markdown(rows).find(" 0 / " + std::to_string(rows[0].side_checks) + " |"), std::string::npos);
}
#endif

// The remeshing edge lengths come from the seed: the same seed gives the same triangulations, another seed
// others, and every length stays within the jitter of the target. The peer row is scored by the same metrics:
// a peer that returns the truth itself scores 0 and precision = recall = 1.
TEST(RunBenchmark, SeededEdgeLengthsAndScoredPeer) {
  BenchmarkDataset d = small_synthetic();
  d.remesh_faces = 5000;
  std::vector<double> lengths;
  BenchmarkHooks hooks;
  hooks.remesh = [&](const Mesh& m, double edge) {
    lengths.push_back(edge);
    return m;
  };
  hooks.peer = [&](const Mesh&) { return d.truth[0]; };
  hooks.peer_name = "truth";
  BenchmarkOptions o;
  o.extract.refine.enabled = false;  // speed: the optimiser is not under test here
  const auto a = run_benchmark({d}, hooks, o);
  o.paper_row = false;  // speed: the paper row is checked on `a` below
  const std::vector<double> first = lengths;
  lengths.clear();
  run_benchmark({d}, hooks, o);
  EXPECT_EQ(lengths, first);
  lengths.clear();
  o.seed = 7;
  run_benchmark({d}, hooks, o);
  ASSERT_EQ(lengths.size(), 3u);
  EXPECT_NE(lengths, first);
  const std::vector<double> factors = benchmark_edge_factors(d.name, d.poses.size(), o.seed, o.edge_jitter);
  for (size_t k = 0; k < lengths.size(); ++k) {
    const double base = 1.08 * std::sqrt(4.0 * d.poses[k].area() / (std::sqrt(3.0) * 5000));
    EXPECT_GE(lengths[k], base * (1.0 - o.edge_jitter) - 1e-12);
    EXPECT_LE(lengths[k], base * (1.0 + o.edge_jitter) + 1e-12);
    EXPECT_DOUBLE_EQ(lengths[k], base * factors[k]) << "pose " << k;
  }
  ASSERT_EQ(a.size(), 1u);
  ASSERT_TRUE(a[0].peer.ran);
  EXPECT_EQ(a[0].peer_name, "truth");
  EXPECT_NEAR(a[0].peer.score.cd_j2j, 0.0, 1e-12);
  EXPECT_NEAR(a[0].peer.score.precision, 1.0, 1e-12);
  EXPECT_NEAR(a[0].peer.score.recall, 1.0, 1e-12);
  // The row's score is the truth of each pose against that pose's joints (recomputed here independently).
  std::vector<const Mesh*> ptr;
  for (const auto& m : d.poses) ptr.push_back(&m);
  const ExtractResult x = extract_skeleton(ptr, d.source_vertex, o.extract);
  std::vector<int> parent;
  for (const auto& j : x.joints) parent.push_back(j.parent);
  std::vector<Skeleton> pred;
  std::vector<double> diag;
  for (size_t k = 0; k < d.poses.size(); ++k)
    pred.push_back(skeleton_from_parents(x.positions[k], parent)), diag.push_back(d.poses[k].bbox_diagonal());
  const SkeletonScore expected = score_skeletons(pred, d.truth, diag, o.tolerance);
  ASSERT_TRUE(a[0].given.scored);
  EXPECT_NEAR(a[0].given.score.cd_j2j, expected.cd_j2j, 1e-12);
  EXPECT_NEAR(a[0].given.score.cd_b2b, expected.cd_b2b, 1e-12);
  EXPECT_NEAR(a[0].given.score.recall, expected.recall, 1e-12);
  EXPECT_EQ(a[0].given.joints, static_cast<int>(x.joints.size()));
  // The "remeshed" poses are the given ones here: the two extractions agree exactly.
  ASSERT_TRUE(a[0].remeshed.ran);
  EXPECT_NEAR(a[0].invariance_cd_j2j, 0.0, 1e-9);
  EXPECT_EQ(a[0].remeshed.joints, a[0].given.joints);
  // The paper row is ExtractOptions::paper() on those poses, scored the same way.
  const ExtractResult p = extract_skeleton(ptr, d.source_vertex, ExtractOptions::paper());
  std::vector<int> paper_parent;
  for (const auto& j : p.joints) paper_parent.push_back(j.parent);
  std::vector<Skeleton> paper_pred;
  for (size_t k = 0; k < d.poses.size(); ++k)
    paper_pred.push_back(skeleton_from_parents(p.positions[k], paper_parent));
  const SkeletonScore paper_expected = score_skeletons(paper_pred, d.truth, diag, o.tolerance);
  ASSERT_TRUE(a[0].paper.ran) << a[0].paper.error;
  EXPECT_EQ(a[0].paper.joints, static_cast<int>(p.joints.size()));
  EXPECT_NEAR(a[0].paper.score.cd_j2j, paper_expected.cd_j2j, 1e-12);
  EXPECT_NEAR(a[0].paper.score.recall, paper_expected.recall, 1e-12);

  // remeshed_dir: the remeshed poses and both runs' skeletons, in the skeleton.json schema.
  const test::TempDir dir("hskel_bench_keep");
  o.remeshed_dir = (std::filesystem::path(dir.path) / "kept").string();
  run_benchmark({d}, hooks, o);
  for (const char* run : {"given", "remeshed"}) {
    std::ifstream in(std::filesystem::path(o.remeshed_dir) / ("synthetic_" + std::string(run) + ".json"));
    ASSERT_TRUE(in) << run;
    const auto j = nlohmann::json::parse(in);
    ASSERT_EQ(j.at("joints").size(), x.joints.size()) << run;
    ASSERT_EQ(j.at("poses").size(), d.poses.size()) << run;
    for (size_t i = 0; i < x.joints.size(); ++i)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(j["joints"][i]["positions"][1][c].get<double>(), x.positions[1](i, c), 1e-9) << run;
  }
  // The given skeleton names the set's own pose files; the remeshed one the poses written beside it.
  std::ifstream given(std::filesystem::path(o.remeshed_dir) / "synthetic_given.json");
  const auto jg = nlohmann::json::parse(given);
  for (size_t k = 0; k < d.poses.size(); ++k) EXPECT_EQ(jg["poses"][k].get<std::string>(), d.files[k]);
  std::ifstream remeshed(std::filesystem::path(o.remeshed_dir) / "synthetic_remeshed.json");
  const auto jr = nlohmann::json::parse(remeshed);
  for (size_t k = 0; k < d.poses.size(); ++k) {
    const std::string file = jr["poses"][k].get<std::string>();
    EXPECT_EQ(std::filesystem::path(file).filename(), "synthetic_" + std::to_string(k) + ".obj");
    EXPECT_TRUE(std::filesystem::exists(file)) << file;
  }
}

TEST(RunBenchmark, EdgeFactorsFollowFromTheSeedAndTheSetsName) {
  // Factors the regression cases were first pinned to, as printed (6 decimals) from the benchmark's runs.
  struct Case {
    std::string name;
    unsigned seed;
    double jitter;
    std::vector<double> factors;
  };
  const std::vector<Case> cases{
      {"cat", 10, 0.1, {0.932953, 1.083434, 0.984440, 1.060120, 1.091906, 0.973179, 0.939839, 1.015699, 1.007362,
                        0.983045}},
      {"cow", 9, 0.1, {1.005538, 0.908416, 1.079373}},
      {"cow", 1, 0.1, {1.074770, 1.018391, 1.088591}},
      {"fox-run", 2, 0.1, {1.086178, 0.914656, 0.943930, 1.086104, 0.986691, 0.929303, 1.016128, 0.914901}}};
  for (const Case& c : cases) {
    const std::vector<double> f = benchmark_edge_factors(c.name, c.factors.size(), c.seed, c.jitter);
    ASSERT_EQ(f.size(), c.factors.size());
    for (size_t k = 0; k < f.size(); ++k)
      EXPECT_NEAR(f[k], c.factors[k], 5e-7) << c.name << " seed " << c.seed << " pose " << k;
  }
  // A prefix of a longer set's factors: pose k's factor does not depend on how many poses follow it.
  const std::vector<double> ten = benchmark_edge_factors("cat", 10, 10, 0.1);
  EXPECT_EQ(benchmark_edge_factors("cat", 3, 10, 0.1), std::vector<double>(ten.begin(), ten.begin() + 3));
  EXPECT_NE(benchmark_edge_factors("lion", 3, 10, 0.1), std::vector<double>(ten.begin(), ten.begin() + 3));
  // The jitter scales one draw per pose.
  const std::vector<double> cow = benchmark_edge_factors("cow", 3, 1, 0.1);
  const std::vector<double> cow5 = benchmark_edge_factors("cow", 3, 1, 0.5);
  for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(cow5[k] - 1.0, 5.0 * (cow[k] - 1.0), 1e-12) << "pose " << k;
  EXPECT_EQ(benchmark_edge_factors("cat", 4, 10, 0.0), std::vector<double>(4, 1.0));
  EXPECT_THROW(benchmark_edge_factors("cat", 3, 1, 1.0), InvalidInput);
  EXPECT_THROW(benchmark_edge_factors("cat", 3, 1, -0.1), InvalidInput);
}

TEST(RunBenchmark, FailuresAreReportedPerSetOrThrown) {
  const BenchmarkDataset& fig = small_synthetic();
  BenchmarkDataset one;
  one.name = "one";
  one.poses = {fig.poses[0]};
  EXPECT_THROW(run_benchmark({one}, {}), InvalidInput);
  BenchmarkDataset bad_truth = fig;
  bad_truth.truth.pop_back();
  EXPECT_THROW(run_benchmark({bad_truth}, {}), InvalidInput);
  BenchmarkOptions bad;
  bad.edge_jitter = 1.5;
  EXPECT_THROW(run_benchmark({fig}, {}, bad), InvalidInput);

  // Two different shapes: the extraction throws; the row keeps the message and the run goes on.
  BenchmarkDataset mixed;
  mixed.name = "mixed";
  mixed.poses = {fig.poses[0], icosphere(3, 0.5)};
  mixed.source_vertex = fig.source_vertex;
  BenchmarkDataset ok = fig;
  BenchmarkOptions o;
  o.extract.refine.enabled = false;
  const auto rows = run_benchmark({mixed, ok}, {}, o);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].given.ran);
  EXPECT_FALSE(rows[0].given.error.empty());
  EXPECT_TRUE(rows[1].given.ran) << rows[1].given.error;
  const std::string md = benchmark_markdown(rows);
  EXPECT_NE(md.find("| mixed | hskel (as given) | 2 | failed: "), std::string::npos);

  // With a remesher (here the identity) the remeshed run and the paper's method fail too, each in its row.
  BenchmarkHooks identity;
  identity.remesh = [](const Mesh& m, double) { return m; };
  const auto remeshed = run_benchmark({mixed}, identity, o);
  ASSERT_EQ(remeshed.size(), 1u);
  EXPECT_FALSE(remeshed[0].paper.ran);
  EXPECT_FALSE(remeshed[0].paper.error.empty());
  const std::string md_remeshed = benchmark_markdown(remeshed);
  EXPECT_NE(md_remeshed.find("| mixed | hskel (remeshed) | 2 | failed: "), std::string::npos);
  EXPECT_NE(md_remeshed.find("| mixed | hskel-paper (remeshed) | 2 | failed: "), std::string::npos);
  const auto j = nlohmann::json::parse(benchmark_json(remeshed, o));
  EXPECT_EQ(j["rows"][0]["paper"]["error"].get<std::string>(), remeshed[0].paper.error);
}

TEST(SharedDatasets, UnknownNamesAndMissingFolder) {
  EXPECT_THROW(load_shared_datasets("/nonexistent/shared/data", {"wolf"}), IoError);
  HSKEL_REQUIRE_SHARED(dir, "");
  EXPECT_THROW(load_shared_datasets(dir, {"octopus"}), InvalidInput);
}

TEST(SharedDatasets, GroundTruthSetsLoadWithTheirTruth) {
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/wolf-all");
  const auto sets = load_shared_datasets(test::shared_data(""), {"wolf", "fox-run", "horse-16"});
  ASSERT_EQ(sets.size(), 3u);
  const BenchmarkDataset& wolf = sets[0];
  EXPECT_EQ(wolf.poses.size(), 7u);
  ASSERT_EQ(wolf.truth.size(), 7u);
  EXPECT_EQ(wolf.truth[0].joints.rows(), 22);  // SOURCES.md: wolf 22 joints / 21 bones
  EXPECT_EQ(wolf.truth[0].bones.size(), 21u);
  // Posed truth differs from the rest (the poses move) but keeps every bone's length (rigid bone transforms).
  EXPECT_GT((wolf.truth[1].joints - wolf.truth[0].joints).norm(), 1e-3);
  for (const auto& [a, b] : wolf.truth[0].bones) {
    const double rest = (wolf.truth[0].joints.row(a) - wolf.truth[0].joints.row(b)).norm();
    const double posed = (wolf.truth[3].joints.row(a) - wolf.truth[3].joints.row(b)).norm();
    EXPECT_NEAR(posed, rest, 1e-4 * wolf.poses[0].bbox_diagonal());
  }
  const BenchmarkDataset& fox = sets[1];
  EXPECT_EQ(fox.poses.size(), 8u);
  ASSERT_EQ(fox.truth.size(), 8u);
  EXPECT_EQ(fox.truth[0].joints.rows(), 24);
  const BenchmarkDataset& horse = sets[2];
  EXPECT_EQ(horse.poses.size(), 16u);
  EXPECT_EQ(horse.remesh_faces, 20000);
  EXPECT_DOUBLE_EQ(horse.paper_seconds, 230.0);
  EXPECT_TRUE(horse.truth.empty());
  // The horse faces +z: its source is the nose, the vertex of largest z (vertex 5229 of the Sumner file).
  EXPECT_EQ(horse.source_vertex, 5229);
}

// The gallop frames' nose is the rest pose's (same triangulation): the first frame's own largest z is a front hoof
// reaching forward, far below the head.
TEST(SharedDatasets, HorseGallopSourceIsTheNose) {
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/horse-gallop");
  const BenchmarkDataset gallop = load_shared_datasets(test::shared_data(""), {"horse-gallop"})[0];
  EXPECT_EQ(gallop.source_vertex, 5229);
  int largest_z = 0;
  gallop.poses[0].V().col(2).maxCoeff(&largest_z);
  const Eigen::RowVector3d nose = gallop.poses[0].V().row(gallop.source_vertex);
  EXPECT_GT(nose.y() - gallop.poses[0].V()(largest_z, 1), 0.3 * gallop.poses[0].bbox_diagonal());
}

}  // namespace
}  // namespace hskel
