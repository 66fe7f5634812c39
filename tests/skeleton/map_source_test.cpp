// Source point on every pose (SPEC stage 1): the intrinsic descriptor match across independently meshed
// poses, the identical-connectivity fast path, and the automatic choice.
#include "hskel/skeleton/map_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "hskel/core/error.h"
#include "hskel/synth/synthetic_figure.h"
#include "hskel/eval/shared_datasets.h"
#include "hskel/io/read_mesh.h"
#include "hskel/mesh/closest_point.h"
#include "test_support.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel {
namespace {

const SyntheticFigure& figure() { return test::cached_synthetic_figure(3, 0.035, 7); }

TEST(MapSource, DescriptorFindsTheNoseOnDifferentTriangulations) {
  const SyntheticFigure& fig = figure();
  const PoseGeometry ref = pose_geometry(fig.poses[0].mesh);
  for (size_t k = 1; k < fig.poses.size(); ++k) {
    const SyntheticPose& pose = fig.poses[k];
    ASSERT_NE(pose.mesh.num_vertices(), fig.poses[0].mesh.num_vertices());
    const PoseGeometry g = pose_geometry(pose.mesh);
    const SourceMatch m = map_source(ref, fig.poses[0].source_vertex, g);
    EXPECT_EQ(m.method, SourceMethod::descriptor);
    const double err = (pose.mesh.V().row(m.vertex) - pose.tips.row(0)).norm() / pose.mesh.bbox_diagonal();
    // Measured: 0.050 and 0.052 of the diagonal (the match lands on the head, a few mesh cells from the
    // nose tip); a wrong tip (a hand, a foot) would be 0.3 or more away.
    EXPECT_LT(err, 0.07) << "pose " << k;
    EXPECT_LT(m.descriptor_error, 0.1);
  }
}

#ifdef HSKEL_HAVE_CGAL
// Real poses, each remeshed to its own triangulation: the horse's nose (the vertex of largest z of the Sumner
// reference) mapped onto 8 poses, checked against the same material point (vertex 5229 of the pose as shipped,
// which shares the reference's connectivity). Before tips were matched by their mutual distances and bulk and the
// trilateration trimmed, 5 of these 8 poses (on the benchmark's triangulations) landed on a hoof, 0.9-1.3 away.
TEST(MapSource, HorseNoseOnRemeshedPoses) {
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/horse-poses");
  const Mesh ref_given = read_mesh(dir + "/horse-poses.obj");
  IsotropicRemeshOptions o;
  o.target_edge_length = 0.012;  // ~19k triangles
  const Mesh ref = isotropic_remesh(ref_given, o);
  int source = 0;
  (ref.V().rowwise() - ref_given.V().row(5229)).rowwise().squaredNorm().minCoeff(&source);
  const PoseGeometry gr = pose_geometry(ref);
  for (int k = 1; k <= 8; ++k) {
    const Mesh given = read_mesh(dir + "/" + std::to_string(k) + ".obj");
    o.target_edge_length = 0.012 * (1.0 + 0.03 * (k % 5 - 2));  // a triangulation of its own
    const Mesh pose = isotropic_remesh(given, o);
    const SourceMatch m = map_source(gr, source, pose_geometry(pose));
    const double err = (pose.V().row(m.vertex) - given.V().row(5229)).norm() / given.bbox_diagonal();
    EXPECT_LT(err, 0.03) << "pose " << k;  // measured 0.012-0.018; an ear is 0.16 away, a hoof 0.35+
  }
}

// Poses `picked` of d as given and `remeshed` (the same poses, each with a triangulation of its own): the source
// placed on the first remeshed pose (chosen automatically there, or the vertex nearest `source`, a vertex of the
// poses as given, which share one triangulation) and mapped onto the others. Per other pose, the distance of the
// mapped vertex from the source's material point, over the diagonal.
std::vector<double> mapped_source_errors(const BenchmarkDataset& d, const std::vector<size_t>& picked,
                                         const std::vector<Mesh>& remeshed, int source, bool automatic) {
  const PoseGeometry ref = pose_geometry(remeshed[0]);
  const int ref_source = automatic ? choose_source(ref).vertex
                                   : ClosestPointQuery(remeshed[0])
                                         .nearest_vertex(d.poses[picked[0]].V().row(source).transpose());
  const SourceMapper mapper(ref, ref_source);
  std::vector<double> errors;
  for (size_t i = 1; i < picked.size(); ++i) {
    const Mesh& given = d.poses[picked[i]];
    const SourceMatch m = mapper.map(pose_geometry(remeshed[i]));
    errors.push_back((remeshed[i].V().row(m.vertex) - given.V().row(source)).norm() / given.bbox_diagonal());
    std::printf("%s pose %zu: source %.4f of the diagonal from the source as given\n", d.name.c_str(), picked[i],
                errors.back());
  }
  return errors;
}

// Every pose of d remeshed to about `faces` triangles of its own (edge length x factor, jittered with the pose
// index), the source mapped from the remeshed reference (mapped_source_errors): per pose k >= 1, its error.
std::vector<double> remeshed_source_errors(const BenchmarkDataset& d, int source, int faces, double factor) {
  std::vector<size_t> all;
  std::vector<Mesh> remeshed;
  for (size_t k = 0; k < d.poses.size(); ++k) {
    IsotropicRemeshOptions o;
    o.target_edge_length = factor * std::sqrt(4.0 * d.poses[k].area() / (std::sqrt(3.0) * faces)) *
                           (1.0 + 0.06 * (static_cast<double>(k % 5) - 2.0));
    all.push_back(k);
    remeshed.push_back(isotropic_remesh(d.poses[k], o));
  }
  return mapped_source_errors(d, all, remeshed, source, false);
}

// The Fox's nose (its automatic source) mapped onto its Run frames, each remeshed to ~4000 triangles of its own,
// checked against the same material point on the frame as posed (shared connectivity). Its ears are tips a
// head's width from the nose; the trilateration can stop nearer an ear than the nose (on the benchmark's
// triangulation of frame 2 it did, and the nearest tip, an ear, was taken: 0.168 off). Measured 0.003-0.020.
TEST(MapSource, FoxNoseOnRemeshedRunFrames) {
  HSKEL_REQUIRE_SHARED(glb, "gltf-rigged/Fox.glb");
  const std::string data = std::filesystem::path(glb).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"fox-run"})[0];
  const std::vector<double> errors =
      remeshed_source_errors(d, choose_source(pose_geometry(d.poses[0])).vertex, 4000, 1.08);
  for (size_t k = 0; k < errors.size(); ++k) EXPECT_LT(errors[k], 0.03) << "frame " << k + 1;
}

// The cat's nose is no tip (its tips are the paws, the tail and the ears), so it is trilaterated from the tips'
// distances. Those change with the pose (nose to hind paw by ~15%); dropping the worst half of the residuals
// then let a point beside an ear, which fits the rest exactly, beat the nose (0.07-0.22 of the diagonal off on
// 8 of the 9 benchmark poses). With the hypotheses checked by shape, 6 of these 9 remeshed poses are within 3% of
// the diagonal (3 before); 4 of the benchmark's 9 (1 before).
TEST(MapSource, CatNoseOnRemeshedPoses) {
  HSKEL_REQUIRE_SHARED(cat0, "sumner-deftransfer/cat-poses/cat-reference.obj");
  const std::string data = std::filesystem::path(cat0).parent_path().parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"cat"})[0];
  const std::vector<double> errors = remeshed_source_errors(d, d.source_vertex, 14000, 1.0);
  int near = 0;
  std::string listed;
  for (double e : errors) near += e < 0.03, listed += " " + std::to_string(e);
  EXPECT_GE(near, 5) << "errors:" << listed;
}

// The benchmark's seed-1 triangulations (edge lengths x the base for each pose) of a reference and one pose where
// the trilateration's best fit is on the wrong side of the head: the cheburashka's pose 2 (the back of its round
// head, 0.237 of the diagonal off) and the lion's pose 1 (0.143 off). The candidates that fit nearly as well are
// scored by shape too, and the nose's is clearly nearer: measured 0.002 and 0.001. (Since every pose tip
// competes in the tip snap, NoseAmongFarTipsWhenTheTipsAreMatchedWrongly below, the lion's source lands on its
// nose tip, 0.013 off, with or without the candidates.)
TEST(MapSource, SourceOnTheRightSideOfTheHeadOnRemeshedPoses) {
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cheburashka-all");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  struct Case {
    std::string name;
    size_t pose;
    double ref_factor, pose_factor;
  };
  for (const Case& c : {Case{"cheburashka", 2, 0.905535, 0.906889}, Case{"lion", 1, 1.098397, 1.059148}}) {
    const BenchmarkDataset d = load_shared_datasets(data, {c.name})[0];
    auto remeshed = [&](size_t k, double factor) {
      IsotropicRemeshOptions o;
      o.target_edge_length =
          factor * 1.08 * std::sqrt(4.0 * d.poses[k].area() / (std::sqrt(3.0) * d.poses[0].num_faces()));
      return isotropic_remesh(d.poses[k], o);
    };
    const Mesh ref = remeshed(0, c.ref_factor), pose = remeshed(c.pose, c.pose_factor);
    const int source = d.source_vertex >= 0 ? d.source_vertex : choose_source(pose_geometry(d.poses[0])).vertex;
    const PoseGeometry gr = pose_geometry(ref), gp = pose_geometry(pose);
    const int ref_source = ClosestPointQuery(ref).nearest_vertex(d.poses[0].V().row(source).transpose());
    auto error = [&](const MapSourceOptions& o) {
      const SourceMatch m = map_source(gr, ref_source, gp, o);
      return (pose.V().row(m.vertex) - d.poses[c.pose].V().row(source)).norm() / d.poses[c.pose].bbox_diagonal();
    };
    MapSourceOptions without;
    without.candidate_samples = 0;
    const double now = error({}), before = error(without);
    std::printf("%s pose %zu: source %.3f of the diagonal off (%.3f without the candidates)\n", c.name.c_str(),
                c.pose, now, before);
    EXPECT_LT(now, 0.03) << c.name;
  }
}

TEST(MapSource, NoseAmongFarTipsWhenTheTipsAreMatchedWrongly) {
  // The lion's poses 4 and 5 on the benchmark's seed-4 triangulations (edge lengths 1.075726 for the reference,
  // 0.905378 and 0.953511 for the poses, times the base): the reference's nose tip is matched to a pose tip 0.16 of
  // the diagonal from the nose, and the trilateration fits that place too. The true nose is a pose tip far from it
  // whose shape cost is 0.23 against 0.55 (pose 4) and 0.26 against 0.22 (pose 5: within a quarter, and a tip).
  // The sources were 0.161 and 0.158 of the diagonal off when only the tips near the trilaterated vertex and the
  // matched one competed, and only when their shape was nearer than the vertex's.
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/lion-poses");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"lion"})[0];
  auto remeshed = [&](size_t k, double factor) {
    IsotropicRemeshOptions o;
    o.target_edge_length =
        factor * 1.08 * std::sqrt(4.0 * d.poses[k].area() / (std::sqrt(3.0) * d.poses[0].num_faces()));
    return isotropic_remesh(d.poses[k], o);
  };
  const Mesh ref = remeshed(0, 1.075726);
  const PoseGeometry gr = pose_geometry(ref);
  const int source = d.source_vertex >= 0 ? d.source_vertex : choose_source(pose_geometry(d.poses[0])).vertex;
  const int ref_source = ClosestPointQuery(ref).nearest_vertex(d.poses[0].V().row(source).transpose());
  for (const auto& [k, factor] : {std::pair<size_t, double>{4, 0.905378}, {5, 0.953511}}) {
    const Mesh pose = remeshed(k, factor);
    const SourceMatch m = map_source(gr, ref_source, pose_geometry(pose));
    const double error = (pose.V().row(m.vertex) - d.poses[k].V().row(source)).norm() / d.poses[k].bbox_diagonal();
    std::printf("lion pose %zu (benchmark seed 4): source %.3f of the diagonal off\n", k, error);
    EXPECT_LT(error, 0.03) << "pose " << k;
  }
}

TEST(MapSource, CowNoseOnEveryPoseOfTheBenchmarksSeed5Remeshing) {
  // The source chosen automatically on the seed-5 remeshing of the cow's reference. With the bulk summed over whole
  // vertex areas at two radii (the seventeenth and eighteenth sessions' code), pose 1's source went 0.0500 of the
  // diagonal off, onto the side of the muzzle: the two nose tips differed by 5.7% in the smaller bulk, quantised at
  // the edge length. With the bulk at six radii, exact, 0.0131 and 0.0084 off; with relative trilateration
  // residuals too, 0.0048 and 0.0084.
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cow-all");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"cow"})[0];
  ASSERT_EQ(d.poses.size(), 3u);
  const int given_source = choose_source(pose_geometry(d.poses[0])).vertex;
  const std::vector<size_t> picked{0, 1, 2};
  const std::vector<double> errors = mapped_source_errors(
      d, picked, test::remesh_like_the_benchmark(d, picked, {1.023221, 1.077249, 0.901548}), given_source, true);
  for (size_t k = 0; k < errors.size(); ++k) EXPECT_LT(errors[k], 0.015) << "pose " << k + 1;
}

TEST(MapSource, CatNoseOnTheBenchmarksSeed3RemeshingOfPosesThatLowerTheHead) {
  // The cat's nose (the benchmark's source, the rest pose's vertex of largest z) mapped from the seed-3 remeshing of
  // the rest pose onto poses 1 and 9; pose 9 sits with its head lowered to a raised paw. With absolute
  // trilateration residuals the feet and tail, 0.7-1.5 sqrt(area) from the nose and stretched by the pose, put both
  // sources on the top of the head: 0.1250 and 0.1924 of the diagonal off. Relative residuals: 0.0115 and 0.0074.
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/cat-poses");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"cat"})[0];
  ASSERT_EQ(d.poses.size(), 10u);
  ASSERT_GE(d.source_vertex, 0);
  const std::vector<size_t> picked{0, 1, 9};
  const std::vector<double> errors = mapped_source_errors(
      d, picked, test::remesh_like_the_benchmark(d, picked, {0.934728, 1.094905, 1.068758}), d.source_vertex, false);
  EXPECT_LT(errors[0], 0.03) << "pose 1";
  EXPECT_LT(errors[1], 0.03) << "pose 9";
}

// The automatic source on a benchmark triangulation of a shared set's reference pose (edge length `factor` times
// the base), its distance to the nose of the pose as given (the vertex of largest z) over the bbox diagonal.
double automatic_source_from_the_nose(const std::string& name, double factor, int seed,
                                      const MapSourceOptions& options = {}) {
  const std::string dir = test::shared_data("hyperspectral-skinning-gt");
  const BenchmarkDataset d = load_shared_datasets(std::filesystem::path(dir).parent_path().string(), {name})[0];
  const Mesh& given = d.poses[0];
  const Mesh m = test::remesh_like_the_benchmark(d, {0}, {factor})[0];
  const AutoSource a = choose_source(pose_geometry(m), options);
  int nose = 0;
  given.V().col(2).maxCoeff(&nose);
  const double err = (m.V().row(a.vertex) - given.V().row(nose)).norm() / given.bbox_diagonal();
  std::printf("%s remeshed (benchmark seed %d): automatic source %.3f of the diagonal from the nose (%s)\n",
              name.c_str(), seed, err, a.reason.c_str());
  return err;
}

TEST(MapSource, AutomaticSourceIsTheWolfsNoseOnItsRemeshedReference) {
  // Seed 5 (edge length 1.019027 times the base): the nose tip's descriptor is 0.043-0.044 from its ears' (which
  // are 0.002 apart), within the twins' tolerance (0.06): taken for a twin, it left the tail as the only unpaired
  // tip, and the tail became the source (0.78 of the diagonal from the nose). Twins are each other's nearest tips,
  // so the nose is unpaired.
  // Seed 6 (0.902658): with six farthest-point samples the nose, sampled first, is no maximum of the centricity,
  // one ear is not found either, and the tail is the only unpaired tip: it was the source, 0.794 of the diagonal
  // from the nose. With one end of the body found, the tips are found again with twelve samples.
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/wolf-all");
  for (const auto& [seed, factor] : {std::pair<int, double>{5, 1.019027}, {6, 0.902658}})
    EXPECT_LT(automatic_source_from_the_nose("wolf", factor, seed), 0.05) << "seed " << seed;
}

TEST(MapSource, AutomaticSourceIsOnTheCowsHeadWhenItsHornsAreNotTwins) {
  // The benchmark's seed-6 triangulation of the cow's reference (1.042120 times the base), its tips from twelve
  // samples: the horns' bulks are 0.0023 and 0.0033 of the area, beyond the twins' tolerance, so both horns are
  // unpaired, and after the tail the most persistent tips: without the symmetry-plane test, a horn and the tail were
  // the ends of the axis, and the tail, nearer the body, became the source. The horns' distances to the paired
  // hooves are 30-33% apart. With twelve samples the chin is the head's most persistent tip (0.095 from the vertex
  // of largest z; the nose 0.04).
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cow-all");
  MapSourceOptions o;
  o.farthest_samples = 12;
  EXPECT_LT(automatic_source_from_the_nose("cow", 1.042120, 6, o), 0.12);
  o.midline_tolerance = 1e9;  // every unpaired tip a candidate
  EXPECT_GT(automatic_source_from_the_nose("cow", 1.042120, 6, o), 0.3);
}

TEST(MapSource, AutomaticSourceIsTheFoxsNoseWhenTwoPawsAreEnds) {
  // The running Fox's reference remeshed as the benchmark's seed 1 does with --edge-jitter 0.3 (1.143577 times the
  // base edge length): two front paws near the symmetry plane are unpaired, and more persistent than the nose (0.35
  // and 0.29 against 0.086). Its ends are the tail, the two paws and the nose; the two most persistent (the rule
  // before) were the tail and a paw, and the paw was the source, 0.42 of the diagonal from the nose. The tail and
  // the nose are the two farthest apart (1.45 x sqrt(area); the paws 1.23-1.30 from the tail).
  HSKEL_REQUIRE_SHARED(dir, "gltf-rigged/Fox.glb");
  EXPECT_LT(automatic_source_from_the_nose("fox-run", 1.143577, 1), 0.05);
}
#endif

TEST(MapSource, IdenticalConnectivityKeepsTheIndex) {
  const Mesh& m = figure().poses[0].mesh;
  Eigen::MatrixX3d V = m.V() * 2.0;  // same connectivity, other embedding
  const Mesh scaled(V, m.F());
  const PoseGeometry a = pose_geometry(m), b = pose_geometry(scaled);
  const SourceMatch s = map_source(a, 17, b);
  EXPECT_EQ(s.vertex, 17);
  EXPECT_EQ(s.method, SourceMethod::identical_connectivity);
  EXPECT_THROW(map_source(a, -1, b), InvalidInput);
}

TEST(MapSource, InvalidOptionsThrow) {
  const PoseGeometry g = pose_geometry(figure().poses[0].mesh);
  MapSourceOptions o;
  o.candidate_samples = -1;
  EXPECT_THROW(SourceMapper(g, 0, o), InvalidInput);
  o = {};
  o.candidate_fit_ratio = 0.5;
  EXPECT_THROW(SourceMapper(g, 0, o), InvalidInput);
  o = {};
  o.refine_radius = 0.0;
  EXPECT_THROW(SourceMapper(g, 0, o), InvalidInput);
  for (double r : {0.0, -0.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o = {};
    o.bulk_radii = {1.0, r};
    EXPECT_THROW(SourceMapper(g, 0, o), InvalidInput) << "bulk radius " << r;
    EXPECT_THROW(choose_source(g, o), InvalidInput) << "bulk radius " << r;
  }
  o = {};
  o.retry_samples = 0;
  EXPECT_THROW(choose_source(g, o), InvalidInput);
  o = {};
  o.midline_tolerance = 0.0;
  EXPECT_THROW(choose_source(g, o), InvalidInput);
  o = {};
  o.end_radius = -1.0;
  EXPECT_THROW(choose_source(g, o), InvalidInput);
  o = {};
  o.bulk_radii.clear();  // the descriptor alone
  EXPECT_NO_THROW(SourceMapper(g, 0, o));
  EXPECT_NO_THROW(SourceMapper(g, 0, MapSourceOptions{}));
}

TEST(MapSource, AutomaticSourceIsTheHeadOfTheSymmetricFigure) {
  const SyntheticPose& pose = figure().poses[0];
  const AutoSource a = choose_source(pose_geometry(pose.mesh));
  const double err = (pose.mesh.V().row(a.vertex) - pose.tips.row(0)).norm() / pose.mesh.bbox_diagonal();
  EXPECT_LT(err, 0.05) << a.reason;
  EXPECT_FALSE(a.reason.empty());
}

// The automatic source on the shared animals, against the hand-picked nose: each reference pose faces +z, so the
// nose is the vertex of largest z. Before the head-or-tail rule the cow's source sat on its rump (the bulkiest
// unpaired tip), the wolf's on its lower jaw (only 0.02 from its nose, so the wolf alone would not tell) and the
// Fox's on its bushy tail. Before the retry with twelve samples the cat's was its tail (0.89 off): with six, its
// tail was the only unpaired tip. Measured: cow 0.042 (the front of a broad muzzle), horse 0.015, lion 0.004, cat
// 0.007, wolf 0.008 of the diagonal; the cow's rump was 0.6 away.
TEST(MapSource, AutomaticSourceIsTheNoseOnTheSharedAnimals) {
  for (const char* rel : {"hyperspectral-skinning-gt/cow-all/cow_clean.obj", "sumner-deftransfer/horse-poses/horse-poses.obj",
                          "sumner-deftransfer/lion-poses/lion-reference.obj",
                          "hyperspectral-skinning-gt/wolf-all/wolf_clean.obj",
                          "sumner-deftransfer/cat-poses/cat-reference.obj"}) {
    HSKEL_REQUIRE_SHARED(path, rel);
    const Mesh m = read_mesh(path);
    const PoseGeometry g = pose_geometry(m);
    const AutoSource a = choose_source(g);
    int nose = 0;
    m.V().col(2).maxCoeff(&nose);
    const double err = (m.V().row(a.vertex) - m.V().row(nose)).norm() / m.bbox_diagonal();
    std::printf("%s: automatic source %.3f of the diagonal from the nose (%s)\n", rel, err, a.reason.c_str());
    EXPECT_LT(err, 0.05) << rel << ": " << a.reason;
  }
}

}  // namespace
}  // namespace hskel
