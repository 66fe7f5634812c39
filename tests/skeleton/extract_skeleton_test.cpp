// End-to-end skeleton extraction (SPEC stages 1-7) on the synthetic figure, whose joints are known and whose
// poses are each meshed on their own grid (different vertex counts and triangulations).
#include "hskel/skeleton/extract_skeleton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <string>

#include "hskel/core/error.h"
#include "hskel/eval/shared_datasets.h"
#include "hskel/eval/skeleton_metrics.h"
#include "hskel/skeleton/map_source.h"
#include "hskel/skeleton/pose_geometry.h"
#include "hskel/synth/synthetic_figure.h"
#include "test_support.h"
#include "two_runs.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/eval/run_benchmark.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel {
namespace {

SyntheticFigure make_figure(double cell, int poses, unsigned seed) {
  return test::cached_synthetic_figure(poses, cell, seed);
}

// Truth joints of pose k plus the end of every last bone, the head's included (a rig's end joints).
Eigen::MatrixX3d truth_joints(const SyntheticFigure& fig, int k) {
  const SyntheticPose& p = fig.poses[k];
  Eigen::MatrixX3d T(p.joints.rows() + p.ends.rows(), 3);
  T << p.joints, p.ends;
  return T;
}

struct ExtractionRun {
  SyntheticFigure fig;
  ExtractResult result;
};

const ExtractionRun& default_run() {
  static const ExtractionRun run = [] {
    ExtractionRun r;
    r.fig = make_figure(0.03, 5, 3);
    std::vector<const Mesh*> poses;
    for (const auto& p : r.fig.poses) poses.push_back(&p.mesh);
    r.result = extract_skeleton(poses, r.fig.poses[0].source_vertex);
    return r;
  }();
  return run;
}

// The truth joints the method must find: all but the valence-2 joints that bend by less than `min_bend_degrees`
// in every pose. Joints bending less than 180 - 160 = 20 degrees are dropped by the paper's angle filter by
// design; this figure's neck and chest bend by at most 25 and 20 degrees (bend scales 0.5 and 0.4 of the limbs'
// 50), so they are asked for only when they bend clearly more than that.
std::vector<int> required_joints(const SyntheticFigure& fig, double min_bend_degrees) {
  std::vector<int> children(fig.joint_names.size(), 0), child(fig.joint_names.size(), -1);
  for (size_t j = 0; j < fig.parents.size(); ++j)
    if (fig.parents[j] >= 0) ++children[fig.parents[j]], child[fig.parents[j]] = static_cast<int>(j);
  std::vector<int> out;
  for (size_t j = 0; j < fig.joint_names.size(); ++j) {
    bool needed = true;
    if (fig.parents[j] >= 0 && children[j] == 1) {
      double smallest = 180.0;
      for (const auto& p : fig.poses) {
        const Eigen::Vector3d a = p.joints.row(fig.parents[j]) - p.joints.row(j);
        const Eigen::Vector3d b = p.joints.row(child[j]) - p.joints.row(j);
        smallest = std::min(smallest, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI);
      }
      needed = 180.0 - smallest >= min_bend_degrees;
    }
    if (needed) out.push_back(static_cast<int>(j));
  }
  const int J = static_cast<int>(fig.joint_names.size());
  for (int t = 0; t < fig.poses[0].tips.rows(); ++t) out.push_back(J + t);  // the bones' ends
  return out;
}

TEST(ExtractSkeleton, SyntheticFigureJointsRecovered) {
  const ExtractionRun& run = default_run();
  const ExtractResult& r = run.result;
  ASSERT_EQ(r.positions.size(), run.fig.poses.size());
  const double diag = run.fig.poses[0].mesh.bbox_diagonal();
  const std::vector<int> required = required_joints(run.fig, 30.0);
  double cd = 0.0, err = 0.0, worst = 0.0;
  int found = 0, needed = 0;
  for (size_t k = 0; k < run.fig.poses.size(); ++k) {
    const Eigen::MatrixX3d T = truth_joints(run.fig, static_cast<int>(k));
    cd += chamfer_joint_to_joint(r.positions[k], T) / diag / run.fig.poses.size();
    const JointMatching m = match_joints(r.positions[k], T, 0.05 * diag);
    std::vector<double> error(T.rows(), -1.0);
    for (const auto& [p, t] : m.pairs) error[t] = (r.positions[k].row(p) - T.row(t)).norm() / diag;
    for (int t : required) {
      ++needed;
      if (error[t] < 0.0) {
        std::printf("  pose %zu: truth joint %d (%s) not recovered within 5%% of the diagonal\n", k, t,
                    t < static_cast<int>(run.fig.joint_names.size()) ? run.fig.joint_names[t].c_str() : "a bone end");
        continue;
      }
      ++found;
      err += error[t];
      worst = std::max(worst, error[t]);
    }
  }
  err /= std::max(found, 1);
  std::printf("synthetic figure: %zu joints (truth %ld, %zu required), CD-J2J %.4f diag, required found %d/%d, "
              "mean error %.4f diag, worst %.4f\n",
              r.joints.size(), static_cast<long>(truth_joints(run.fig, 0).rows()), required.size(), cd, found,
              needed, err, worst);
  // Issue 3 asks for every true joint and a mean error under 2% of the diagonal. Measured: all 80 (16 per pose)
  // within 5%, mean error 0.0062, worst 0.026, CD-J2J 0.0062 (0.0073, 0.027 and 0.0085 with FitJointsOptions::lambda
  // 1). (Before junctions were held within junction_reach of their Reeb node and lambda was raised to 1: 78 of 80,
  // the chest junction 0.051 off in the two poses whose spine bends most.)
  EXPECT_EQ(found, needed);
  EXPECT_LT(err, 0.02);
  EXPECT_LT(cd, 0.02);
}

// Mirror twins keep their side in every pose, end to end. Until the mapped source was refined by its shape
// (map_source.h), pose 3 of this figure had its arms swapped: the source it got was 0.03-0.05 of the diagonal off
// the head's tip, which moved the small ball the orientation is read in. Over 16 figures (8 seeds, 3 and 4 limbs,
// 5 poses) 3 of 224 constraint-poses are now on the wrong side (13 before the refinement, 65 with the orientation
// read at a fixed half of the limbs' distance from the source).
TEST(ExtractSkeleton, MirrorTwinsKeepTheirSideInEveryPose) {
  // Left and right limbs have identical geodesic descriptors; the orientation test must settle them. The figure's
  // tips are known per limb in every pose, so every pose's constraint i must sit on the limb it sits on in the
  // reference (several of these poses need a mirror swap after the assignment).
  const ExtractionRun& run = default_run();
  const ExtractResult& r = run.result;
  const double diag = run.fig.poses[0].mesh.bbox_diagonal();
  auto nearest_tip = [&](size_t k, int vertex, double* distance) {
    const SyntheticPose& p = run.fig.poses[k];
    const Eigen::RowVector3d x = p.mesh.V().row(vertex);
    Eigen::Index t = 0;
    *distance = std::sqrt((p.tips.rowwise() - x).rowwise().squaredNorm().minCoeff(&t));
    return static_cast<int>(t);
  };
  for (size_t i = 0; i < r.constraints.size(); ++i) {
    double d = 0.0;
    const int limb = nearest_tip(0, r.poses[0].extremity_vertices[i], &d);
    ASSERT_LT(d, 0.05 * diag) << "constraint " << i << " is on no limb tip";
    for (size_t k = 1; k < r.poses.size(); ++k) {
      EXPECT_EQ(nearest_tip(k, r.poses[k].extremity_vertices[i], &d), limb) << "pose " << k << ", constraint " << i;
      EXPECT_LT(d, 0.05 * diag) << "pose " << k << ", constraint " << i;
    }
  }
}

TEST(ExtractSkeleton, BoneLengthsEqualAcrossPoses) {
  const ExtractResult& r = default_run().result;
  EXPECT_LT(r.bone_length_spread, 1e-6);
  for (size_t j = 0; j < r.joints.size(); ++j) {
    if (r.joints[j].parent < 0) continue;
    for (size_t k = 1; k < r.positions.size(); ++k) {
      const double l0 = (r.positions[0].row(j) - r.positions[0].row(r.joints[j].parent)).norm();
      const double lk = (r.positions[k].row(j) - r.positions[k].row(r.joints[j].parent)).norm();
      EXPECT_NEAR(lk, l0, 1e-9 * (1.0 + l0));
    }
  }
}

TEST(ExtractSkeleton, TreeStructureMatchesTheFigure) {
  const ExtractResult& r = default_run().result;
  // Four limbs: the consensus tree has the root branch, the spine, and one branch per limb.
  EXPECT_EQ(r.constraints.size(), 4u);
  EXPECT_EQ(r.branches.size(), 6u);
  int roots = 0, tips = 0, junctions = 0;
  for (const auto& j : r.joints) {
    roots += j.kind == JointKind::root;
    tips += j.kind == JointKind::tip;
    junctions += j.kind == JointKind::junction;
  }
  EXPECT_EQ(roots, 1);
  EXPECT_EQ(tips, 4);
  EXPECT_EQ(junctions, 2);
  for (const auto& p : r.poses) EXPECT_EQ(p.reeb_loops, 0);
}

TEST(ExtractSkeleton, NoSpuriousJointOnStraightLimbSegments) {
  const ExtractionRun& run = default_run();
  // In every pose, every detected valence-2 joint lies near a true joint (a knee, an elbow, a hip, the neck ...;
  // not a bone end), not in the middle of a rigid bone (bones are 0.25 long, 0.15 of the diagonal). Measured:
  // within 0.03 of the diagonal.
  const double diag = run.fig.poses[0].mesh.bbox_diagonal();
  for (size_t k = 0; k < run.fig.poses.size(); ++k) {
    const Eigen::MatrixX3d& T = run.fig.poses[k].joints;
    for (size_t j = 0; j < run.result.joints.size(); ++j) {
      if (run.result.joints[j].kind != JointKind::joint) continue;
      const double d = std::sqrt((T.rowwise() - run.result.positions[k].row(j)).rowwise().squaredNorm().minCoeff());
      EXPECT_LT(d, 0.04 * diag) << "pose " << k << ", joint " << run.result.joints[j].name;
    }
  }
}

// The same figure meshed on a finer grid (the same poses, other triangulations): each limb's sections start at
// the same place on both, and the joints agree. A limb's sections start at the farthest point from its tip of
// its loop of f just past the split saddle (ExtractOptions::limb_saddle_offset). Measured: the first sections'
// centres within 0.0027 of the diagonal, joints (CD-J2J, mean over the poses) 0.0027 apart. From the limb's first
// isocurve of f common to every pose instead (limb_saddle_offset = 0), whose level moves with the triangulation:
// 0.026 and 0.0047.
TEST(ExtractSkeleton, LimbSectionsStartAtTheSamePlaceOnAFinerMeshing) {
  const ExtractionRun& coarse = default_run();
  const SyntheticFigure& fine = make_figure(0.022, 5, 3);
  ASSERT_GT(fine.poses[0].mesh.num_faces(), 1.5 * coarse.fig.poses[0].mesh.num_faces());
  std::vector<const Mesh*> poses;
  for (const auto& p : fine.poses) poses.push_back(&p.mesh);
  const ExtractResult r = extract_skeleton(poses, fine.poses[0].source_vertex);
  const ExtractResult& c = coarse.result;
  const double diag = coarse.fig.poses[0].mesh.bbox_diagonal();
  int limbs = 0;
  for (size_t b = 0; b < c.branches.size(); ++b) {
    if (c.branches[b].size() != 1 || c.branch_parent[b] < 0) continue;
    size_t q = 0;
    while (q < r.branches.size() && r.branches[q] != c.branches[b]) ++q;
    ASSERT_LT(q, r.branches.size()) << "limb " << b << " missing on the finer meshing";
    ASSERT_FALSE(c.branch_profile[b].empty());
    ASSERT_FALSE(r.branch_profile[q].empty());
    ++limbs;
    const double apart = (c.branch_profile[b].front().center - r.branch_profile[q].front().center).norm() / diag;
    std::printf("limb %zu: first sections %.4f of the diagonal apart\n", b, apart);
    EXPECT_LT(apart, 0.008) << "limb " << b;
  }
  EXPECT_EQ(limbs, 4);
  ASSERT_EQ(r.positions.size(), c.positions.size());
  double cd = 0.0;
  for (size_t k = 0; k < c.positions.size(); ++k)
    cd += chamfer_joint_to_joint(c.positions[k], r.positions[k]) / diag / c.positions.size();
  std::printf("coarse and fine meshing: %zu and %zu joints, CD-J2J %.4f of the diagonal\n", c.joints.size(),
              r.joints.size(), cd);
  EXPECT_LT(cd, 0.004);
}

TEST(ExtractSkeleton, SmoothedCurvatureSeparatesJointsFromTriangulationNoise) {
  // The figure's poses are meshed independently, so the per-vertex mean curvature of corresponding isocurves differs
  // by the meshes' noise even where the figure is rigid; smoothed at a fixed scale (curvature_smoothing) part of that
  // noise goes, while the bends at the joints stay: the median of D over every isocurve drops, and more than its
  // largest value does. D here is the largest change over the poses (the paper's rule, which keeps each pose's
  // noise; measured: median 0.263 -> 0.200, largest 3.59 -> 3.03). With the mean change (the default,
  // ExtractOptions::curvature_change) part of the noise is averaged out over the poses already, and the smoothing
  // lowers the median and the largest alike (measured: 0.240 -> 0.193 and 3.27 -> 2.67; over the benchmark's
  // seeds 1-5 it still lowers the mean triangulation invariance of the ten real sets, 0.0068 -> 0.0064).
  const ExtractionRun& run = default_run();
  std::vector<const Mesh*> poses;
  for (const auto& p : run.fig.poses) poses.push_back(&p.mesh);
  ExtractOptions smoothed;
  smoothed.score.curvature_change = CurvatureChange::largest;
  ExtractOptions raw = smoothed;
  raw.score.curvature_smoothing = 0.0;
  const ExtractResult r = extract_skeleton(poses, run.fig.poses[0].source_vertex, raw);
  const ExtractResult sm = extract_skeleton(poses, run.fig.poses[0].source_vertex, smoothed);
  auto median_and_max = [](const ExtractResult& e) {
    std::vector<double> d;
    for (const auto& profile : e.branch_profile)
      for (const auto& s : profile) d.push_back(s.D);
    std::sort(d.begin(), d.end());
    return std::make_pair(d[d.size() / 2], d.back());
  };
  const auto [median_raw, max_raw] = median_and_max(r);
  const auto [median_smooth, max_smooth] = median_and_max(sm);
  std::printf("D per vertex: median %.4f, largest %.4f; smoothed: median %.4f, largest %.4f\n", median_raw, max_raw,
              median_smooth, max_smooth);
  ExtractOptions raw_mean;
  raw_mean.score.curvature_smoothing = 0.0;
  const auto [median_raw_mean, max_raw_mean] =
      median_and_max(extract_skeleton(poses, run.fig.poses[0].source_vertex, raw_mean));
  const auto [median_mean, max_mean] = median_and_max(run.result);
  std::printf("D as the mean change, per vertex: median %.4f, largest %.4f; smoothed: median %.4f, largest %.4f\n",
              median_raw_mean, max_raw_mean, median_mean, max_mean);
  EXPECT_LT(median_smooth, 0.85 * median_raw);
  EXPECT_GT(max_smooth / median_smooth, 1.05 * max_raw / median_raw);
}

TEST(ExtractSkeleton, TimingsReported) {
  const ExtractTimings& t = default_run().result.timings;
  EXPECT_GT(t.harmonic, 0.0);
  EXPECT_GT(t.reeb, 0.0);
  EXPECT_GE(t.total, t.harmonic + t.reeb);
}

TEST(ExtractSkeleton, PosesOfDifferentCharactersAreRejectedNamingThePose) {
  const ExtractionRun& run = default_run();
  SyntheticFigureOptions o;
  o.num_limbs = 2;
  o.num_poses = 1;
  o.cell_size = 0.04;
  const SyntheticFigure other = synthetic_figure(o);
  const std::vector<const Mesh*> poses{&run.fig.poses[0].mesh, &other.poses[0].mesh};
  try {
    extract_skeleton(poses, run.fig.poses[0].source_vertex);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("pose 1"), std::string::npos) << e.what();
  }
}

// The reference's entry of pose_sources is its source: the same skeleton as with the source passed directly, no
// automatic choice; passing another source as well is an error.
TEST(ExtractSkeleton, ReferenceEntryOfPoseSourcesIsItsSource) {
  const ExtractionRun& run = default_run();
  std::vector<const Mesh*> poses;
  for (const auto& p : run.fig.poses) poses.push_back(&p.mesh);
  const int source = run.fig.poses[0].source_vertex;
  ExtractOptions o;
  o.source.pose_sources.assign(poses.size(), -1);
  o.source.pose_sources[0] = source;
  const ExtractResult r = extract_skeleton(poses, -1, o);
  EXPECT_EQ(r.poses[0].source_vertex, source);
  EXPECT_TRUE(r.source_choice.empty()) << r.source_choice;
  ASSERT_EQ(r.joints.size(), run.result.joints.size());
  for (size_t k = 0; k < poses.size(); ++k) {
    EXPECT_EQ(r.poses[k].source_vertex, run.result.poses[k].source_vertex) << k;
    EXPECT_LT((r.positions[k] - run.result.positions[k]).cwiseAbs().maxCoeff(), 1e-9) << k;
  }
  const int other = source == 0 ? 1 : 0;
  try {
    extract_skeleton(poses, other, o);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("given twice"), std::string::npos) << e.what();
  }
}

TEST(ExtractSkeleton, InvalidArgumentsThrow) {
  const ExtractionRun& run = default_run();
  const std::vector<const Mesh*> one{&run.fig.poses[0].mesh};
  EXPECT_THROW(extract_skeleton(one, 0), InvalidInput);
  const std::vector<const Mesh*> two{&run.fig.poses[0].mesh, &run.fig.poses[1].mesh};
  EXPECT_THROW(extract_skeleton(two, -3), InvalidInput);
  ExtractOptions o;
  o.reference = 5;
  EXPECT_THROW(extract_skeleton(two, 0, o), InvalidInput);
  ExtractOptions offset;
  offset.correspondence.limb_saddle_offset = -1.0;
  std::string why;
  EXPECT_FALSE(offset.is_valid(&why));
  EXPECT_NE(why.find("limb_saddle_offset"), std::string::npos);
  EXPECT_THROW(extract_skeleton(two, 0, offset), InvalidInput);
  for (double taper : {-0.1, 2.0}) {  // in [0, end_margin = 1.5]
    ExtractOptions t;
    t.score.end_margin_taper = taper;
    EXPECT_FALSE(t.is_valid(&why)) << taper;
    EXPECT_NE(why.find("end_margin_taper"), std::string::npos);
  }
  ExtractOptions outliers;
  outliers.score.curvature_outlier_poses = -1;
  EXPECT_FALSE(outliers.is_valid(&why));
  EXPECT_NE(why.find("curvature_outlier_poses"), std::string::npos);
  ExtractOptions chain;
  chain.placement.chain_reach = -0.01;
  EXPECT_FALSE(chain.is_valid(&why));
  EXPECT_NE(why.find("placement.chain_reach"), std::string::npos);
  for (double w : {0.0, 1.5}) {  // in (0, 1]
    ExtractOptions tip;
    tip.score.articulation_tip_window = w;
    EXPECT_FALSE(tip.is_valid(&why)) << w;
    EXPECT_NE(why.find("articulation_tip_window"), std::string::npos);
  }
  for (double t : {-0.1, std::numeric_limits<double>::infinity()}) {
    ExtractOptions twins;
    twins.constraints.twin_distance_tolerance = t;
    EXPECT_FALSE(twins.is_valid(&why)) << t;
    EXPECT_NE(why.find("twin_distance_tolerance"), std::string::npos);
  }
  for (double f : {-0.1, 1.0}) {  // in [0, 1)
    ExtractOptions plateau;
    plateau.placement.plateau_fraction = f;
    EXPECT_FALSE(plateau.is_valid(&why)) << f;
    EXPECT_NE(why.find("plateau_fraction"), std::string::npos);
  }
}

// No source given (-1): the source is chosen on the reference (the head tip of the figure), said why, and
// recorded as "automatic"; the other poses get it mapped as usual.
TEST(ExtractSkeleton, AutomaticSourceWhenNoneGiven) {
  const ExtractionRun& run = default_run();
  const std::vector<const Mesh*> two{&run.fig.poses[0].mesh, &run.fig.poses[1].mesh};
  ExtractOptions o;
  o.refine.enabled = false;
  std::string said;
  Reporter rep;
  rep.on_log = [&](LogLevel, const std::string& m) {
    if (m.rfind("no source given", 0) == 0) said = m;
  };
  const ExtractResult r = extract_skeleton(two, -1, o, rep);
  EXPECT_FALSE(r.source_choice.empty());
  EXPECT_NE(said.find(r.source_choice), std::string::npos);
  EXPECT_EQ(r.poses[0].source_method, SourceMethod::automatic);
  const SyntheticPose& p0 = run.fig.poses[0];
  const double err = (p0.mesh.V().row(r.poses[0].source_vertex) - p0.tips.row(0)).norm() / p0.mesh.bbox_diagonal();
  EXPECT_LT(err, 0.05) << r.source_choice;
  const SyntheticPose& p1 = run.fig.poses[1];
  const double err1 = (p1.mesh.V().row(r.poses[1].source_vertex) - p1.tips.row(0)).norm() / p1.mesh.bbox_diagonal();
  EXPECT_LT(err1, 0.07);  // mapped onto the head of pose 1 (a hand or foot is 0.3+ away)
}

// Mirror twins carry the same joints. Cheburashka's right arm splits off f's body branch so near its hand that
// no isocurve of f on it is common to all 12 poses; it now borrows its split saddle from the left arm, and both
// arms get limb sections and an elbow (before: the right arm was one bone, its elbow 0.12 of the diagonal from
// any joint). Every tip's chain up to its junction must have a twin of the same length: the shape has three twin
// pairs (feet, arms, ears) and no unpaired tip besides the face, the source.
TEST(ExtractSkeleton, MirrorTwinsCarryTheSameJointsOnCheburashka) {
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cheburashka-all");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"cheburashka"})[0];
  std::vector<const Mesh*> poses;
  for (const Mesh& m : d.poses) poses.push_back(&m);
  const ExtractResult r = extract_skeleton(poses, d.source_vertex);
  std::vector<int> children(r.joints.size(), 0);
  for (const ExtractedJoint& j : r.joints)
    if (j.parent >= 0) ++children[j.parent];
  std::map<int, int> chains;  // chain length -> number of tips
  int tips = 0;
  for (size_t j = 0; j < r.joints.size(); ++j) {
    if (r.joints[j].kind != JointKind::tip) continue;
    ++tips;
    int length = 0;
    for (int x = static_cast<int>(j); x >= 0 && children[x] <= 1 && r.joints[x].kind != JointKind::root; x = r.joints[x].parent)
      ++length;
    ++chains[length];
  }
  EXPECT_EQ(tips, 6);
  for (const auto& [length, count] : chains) EXPECT_EQ(count % 2, 0) << count << " tip chain(s) of " << length << " joints";
}

TEST(ExtractSkeleton, CheburashkaArmsBendNearTheirHands) {
  // The cheburashka's arms bend within two local radii of their hands, where the articulation change had no
  // window towards the hand; D alone found a joint there on some triangulations and not on others. With the
  // shorter window towards a limb's tip (ExtractOptions::articulation_tip_window) each arm gets it as given:
  // shoulder and that joint, against the shoulder alone with full windows and the per-vertex mean curvature (the
  // smoothed curvature, ExtractOptions::curvature_smoothing, finds the joint with full windows too, with the tip
  // margin in local radii: both runs below get it; with full windows, the pointed hand's margin in its median radius,
  // ExtractOptions::pointed_tip_ratio, leaves the shoulder alone again). Feet and ears keep one joint.
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cheburashka-all");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"cheburashka"})[0];
  std::vector<const Mesh*> poses;
  for (const Mesh& m : d.poses) poses.push_back(&m);
  // The joints between each tip and its junction (or the root).
  auto chain_joints = [](const ExtractResult& r) {
    std::map<int, int> out;
    for (size_t j = 0; j < r.joints.size(); ++j) {
      if (r.joints[j].kind != JointKind::tip) continue;
      int n = 0;
      for (int x = r.joints[j].parent; x >= 0 && r.joints[x].kind == JointKind::joint; x = r.joints[x].parent) ++n;
      out[static_cast<int>(j)] = n;
    }
    return out;
  };
  // The hands: the tips nearest the truth's arm ends (joints 10 and 12 of its TGF file).
  auto is_hand = [&](const ExtractResult& r, int tip) {
    const Eigen::RowVector3d p = r.positions[0].row(tip);
    return (d.truth[0].joints.row(9) - p).norm() < 0.1 * d.poses[0].bbox_diagonal() ||
           (d.truth[0].joints.row(11) - p).norm() < 0.1 * d.poses[0].bbox_diagonal();
  };
  const ExtractResult now = extract_skeleton(poses, d.source_vertex);
  ExtractOptions full;
  full.score.articulation_tip_window = 1.0;
  full.score.pointed_tip_ratio = 0.0;
  ExtractOptions full_smoothed = full;
  full.score.curvature_smoothing = 0.0;
  const ExtractResult before = extract_skeleton(poses, d.source_vertex, full);
  const ExtractResult smoothed = extract_skeleton(poses, d.source_vertex, full_smoothed);
  int hands = 0;
  for (const auto& [tip, n] : chain_joints(now)) {
    if (is_hand(now, tip)) {
      ++hands;
      EXPECT_EQ(n, 2) << "hand tip " << tip;
    } else {
      EXPECT_EQ(n, 1) << "tip " << tip;
    }
  }
  EXPECT_EQ(hands, 2);
  int hands_before = 0, hands_smoothed = 0;
  for (const auto& [tip, n] : chain_joints(before)) {
    if (is_hand(before, tip)) {
      ++hands_before;
      EXPECT_EQ(n, 1) << "hand tip " << tip << " with full windows, per-vertex curvature";
    }
  }
  for (const auto& [tip, n] : chain_joints(smoothed)) {
    if (is_hand(smoothed, tip)) {
      ++hands_smoothed;
      EXPECT_EQ(n, 2) << "hand tip " << tip << " with full windows, smoothed curvature";
    }
  }
  EXPECT_EQ(hands_before, 2);
  EXPECT_EQ(hands_smoothed, 2);
}

TEST(ExtractSkeleton, CowChestAndPelvisAreTwoJunctions) {
  // The cow's armpit and groin saddles are 42 apart under its belly, less than the body's radius there (48),
  // while its chest and pelvis are a body length apart: junctions are merged by their distance along the body's
  // axis, not by the distance between the saddles (which merged them).
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cow-all");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"cow"})[0];
  std::vector<const Mesh*> poses;
  for (const Mesh& m : d.poses) poses.push_back(&m);
  const ExtractResult r = extract_skeleton(poses, d.source_vertex);
  // The tips nearest the rig's front hooves (truth joints 4 and 6) and hind hooves (11 and 13), in pose 0.
  const Eigen::MatrixX3d& P = r.positions[0];
  auto junction_above_tip_near = [&](int truth_joint) {
    int best = -1;
    double best_d = 0.0;
    for (size_t j = 0; j < r.joints.size(); ++j) {
      if (r.joints[j].kind != JointKind::tip) continue;
      const double dist = (P.row(j) - d.truth[0].joints.row(truth_joint)).norm();
      if (best < 0 || dist < best_d) best = static_cast<int>(j), best_d = dist;
    }
    int x = best;
    while (x >= 0 && r.joints[x].kind != JointKind::junction) x = r.joints[x].parent;
    return x;
  };
  const int front_l = junction_above_tip_near(4), front_r = junction_above_tip_near(6);
  const int hind_l = junction_above_tip_near(11), hind_r = junction_above_tip_near(13);
  ASSERT_GE(front_l, 0);
  ASSERT_GE(hind_l, 0);
  EXPECT_EQ(front_l, front_r);
  EXPECT_EQ(hind_l, hind_r);
  EXPECT_NE(front_l, hind_l);
  EXPECT_GT((P.row(front_l) - P.row(hind_l)).norm(), 0.15 * d.poses[0].bbox_diagonal());
}

TEST(ExtractSkeleton, SharedConnectivityFastPathGivesTheGeneralPathsAnswer) {
  // The lion's poses share one triangulation, so their source and extremities are taken by index. The same
  // poses with their vertices renumbered (the same surfaces and triangles) take the general path, which matches
  // the extremities on each pose; the sources are given, the same points. The two runs must agree: with the
  // reference's distance fields reused on the shared poses they were 0.0115 of the diagonal apart (cat 0.0109),
  // with each pose's own 0.0014. (What is left: the general path finds 9 of the 25 extremities one or two
  // vertices off the reference's.)
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/lion-poses");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"lion"})[0];
  const int source = choose_source(pose_geometry(d.poses[0])).vertex;
  std::vector<Mesh> renumbered;
  std::vector<int> sources;
  for (size_t k = 0; k < d.poses.size(); ++k) {
    const Mesh& m = d.poses[k];
    std::vector<int> perm(m.num_vertices());  // new index of each old vertex: reversed, then rotated by k
    for (int v = 0; v < m.num_vertices(); ++v)
      perm[v] = k == 0 ? v : (m.num_vertices() - 1 - v + static_cast<int>(k) * 977) % m.num_vertices();
    Eigen::MatrixX3d V(m.num_vertices(), 3);
    Eigen::MatrixX3i F(m.num_faces(), 3);
    for (int v = 0; v < m.num_vertices(); ++v) V.row(perm[v]) = m.V().row(v);
    for (int f = 0; f < m.num_faces(); ++f)
      for (int c = 0; c < 3; ++c) F(f, c) = perm[m.F()(f, c)];
    renumbered.emplace_back(V, F);
    sources.push_back(perm[source]);
  }
  ASSERT_TRUE(same_connectivity(d.poses[0], d.poses[1]));
  ASSERT_FALSE(same_connectivity(renumbered[0], renumbered[1]));
  std::vector<const Mesh*> shared, general;
  for (const Mesh& m : d.poses) shared.push_back(&m);
  for (const Mesh& m : renumbered) general.push_back(&m);
  ExtractOptions given_sources;
  given_sources.source.pose_sources = sources;
  const ExtractResult a = extract_skeleton(shared, source), b = extract_skeleton(general, source, given_sources);
  EXPECT_EQ(a.poses[1].source_method, SourceMethod::identical_connectivity);
  ASSERT_EQ(a.joints.size(), b.joints.size());
  EXPECT_LT(test::mean_joints_apart(a, b, d.poses), 0.004);
}

#ifdef HSKEL_HAVE_CGAL
TEST(ExtractSkeleton, HorseHoovesKeepTheirSideOnRemeshedPoses) {
  // Each horse pose remeshed on its own; the sides are known from the poses as given, which share one
  // triangulation. The hind hooves share their distance to the nose with the tail (one distance group of three,
  // the paper's rule; with twin groups, ExtractOptions::twin_groups, a pair of their own), so they were never
  // mirror-tested, and seen from the nose their distance gradients are nearly parallel: they were swapped in 6 of
  // 15 benchmark poses. Now they are twins, read from every landmark.
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/horse-poses");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"horse-16"})[0];
  const std::vector<size_t> picked{0, 2, 3, 4, 8, 9};
  std::vector<Mesh> remeshed;
  for (size_t i = 0; i < picked.size(); ++i) {
    IsotropicRemeshOptions o;
    o.target_edge_length = std::sqrt(4.0 * d.poses[picked[i]].area() / (std::sqrt(3.0) * 19000)) *
                           (1.0 + 0.05 * (static_cast<double>(i % 5) - 2.0));
    remeshed.push_back(isotropic_remesh(d.poses[picked[i]], o));
  }
  std::vector<const Mesh*> poses;
  for (const Mesh& m : remeshed) poses.push_back(&m);
  const int source = ClosestPointQuery(remeshed[0]).nearest_vertex(d.poses[0].V().row(d.source_vertex).transpose());
  ExtractOptions o;
  o.refine.enabled = false;
  const ExtractResult r = extract_skeleton(poses, source, o);
  test::expect_extremities_on_their_limbs(d, picked, remeshed, r, "horse-16");
}

TEST(ExtractSkeleton, HumanFeetKeepTheirSideOnRemeshedPoses) {
  // A human's feet, seen from its head, its hands and each other, have an unclear orientation. On remesh_each's
  // triangulations (edge lengths by pose index) the crane's poses 4 and 6 and the samba's poses 2 and 4 had their
  // feet swapped (orientation votes 0.003-0.27, some of the wrong sign). The feet's geodesic distances to the hands,
  // settled first, tell a straight assignment from a crossed one. (The benchmark's remeshings where the hands
  // followed the feet's wrong sides are rows of tests/regression.)
  HSKEL_REQUIRE_SHARED(dir, "vlasic-mesh-animation/crane");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  struct Case {
    std::string name;
    std::vector<size_t> picked;
  };
  for (const Case& c : {Case{"crane", {0, 4, 6}}, Case{"samba", {0, 2, 4}}}) {
    const BenchmarkDataset d = load_shared_datasets(data, {c.name})[0];
    std::vector<double> factor;  // of the edge length, per picked pose
    for (size_t k : c.picked) factor.push_back(1.0 + 0.05 * (static_cast<double>(k % 5) - 2.0));
    const std::vector<Mesh> remeshed = test::remesh_like_the_benchmark(d, c.picked, factor);
    std::vector<const Mesh*> poses;
    for (const Mesh& m : remeshed) poses.push_back(&m);
    const int given = d.source_vertex >= 0 ? d.source_vertex : choose_source(pose_geometry(d.poses[0])).vertex;
    const int source = ClosestPointQuery(remeshed[0]).nearest_vertex(d.poses[0].V().row(given).transpose());
    ExtractOptions o;
    o.refine.enabled = false;
    const ExtractResult r = extract_skeleton(poses, source, o);
    ASSERT_EQ(r.constraints.size(), 4u) << c.name << ": feet and hands";
    test::expect_extremities_on_their_limbs(d, c.picked, remeshed, r, c.name);
  }
}

TEST(ExtractSkeleton, CatSpineJointsAgreeOnRemeshedPoses) {
  // The cat's spine is a short, thick branch: the end margins leave a narrow window, and the peak of its D fell
  // inside it as given and just outside it on remeshed poses, so one run had a spine joint and the other not. The
  // margins' edges are tapered now (ExtractOptions::end_margin_taper). Measured on these remeshings: 23 joints as
  // given and 22 remeshed, 0.0144 of the diagonal apart, with the hard edge (taper 0); 22 and 22, 0.0108, with the
  // taper; 0.0102 with the fit held to per-curve levels; 0.0105 with D leaving out one pose's change; 0.0085
  // after the thirteenth session's changes (articulation_tip_window, branch-root joints on leaf branches only);
  // 0.0079 with FitJointsOptions::lambda 10.
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/cat-poses");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const test::GivenAndRemeshed s = test::given_and_remeshed(data, "cat");
  auto run = [&](double taper) {
    ExtractOptions o;
    o.score.end_margin_taper = taper;
    const test::BothRuns r = test::extract_both(s, o);
    std::printf("cat, end margin taper %.2f: %zu joints as given, %zu remeshed, %.4f of the diagonal apart\n", taper,
                r.given.joints.size(), r.remeshed.joints.size(), r.apart);
    return std::make_pair(r.given.joints.size() == r.remeshed.joints.size(), r.apart);
  };
  const auto [same_count, apart] = run(ExtractOptions{}.score.end_margin_taper);
  EXPECT_TRUE(same_count);
  EXPECT_LT(apart, 0.0125);
}

TEST(ExtractSkeleton, CheburashkaChestHasNoJointPastItsJunctionOnRemeshedPoses) {
  // The cheburashka's body below its ears' junction is an inner branch. Its first isocurve, 0.037 of sqrt(area)
  // past the junction, carried a branch-root joint, which the angle filter dropped as given (160.9 degrees) and
  // kept on remeshed poses (156-157 degrees). Only leaf branches get one now (ExtractOptions::branch_root_joints).
  // Measured on these remeshings: 18 joints as given and 20 remeshed, 0.0212 of the diagonal apart, with a
  // branch-root joint on every branch; 18 and 18, 0.0164, without it; 0.0157 with the source's side checked too
  // (correct_source_side.h). The benchmark's seeds 1-3: 0.0082-0.0111.
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cheburashka-all");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const test::GivenAndRemeshed s = test::given_and_remeshed(data, "cheburashka");
  const test::BothRuns r = test::extract_both(s);
  std::printf("cheburashka: %zu joints as given, %zu remeshed, %.4f of the diagonal apart\n", r.given.joints.size(),
              r.remeshed.joints.size(), r.apart);
  EXPECT_EQ(r.given.joints.size(), r.remeshed.joints.size());
  EXPECT_LT(r.apart, 0.018);
}

TEST(ExtractSkeleton, CowUdderIsAnExtremityOnEveryTriangulation) {
  // The cow's udder is a small bump whose Poisson maximum has a relative persistence of 0.0094-0.0100 on the
  // reference pose (as given and on two remeshings). The old default threshold, 0.01, sat on it: 10 extremities as
  // given and 9 on these remeshings, and the joints of the two runs were 0.0178 of the diagonal apart (0.0060 now).
  // HarmonicFieldOptions::min_persistence is 0.0075 now, between the udder and the cheburashka's bumps (<= 0.0061).
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cow-all");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const test::GivenAndRemeshed s = test::given_and_remeshed(data, "cow");
  const test::BothRuns r = test::extract_both(s);
  std::printf("cow: %zu / %zu extremities, %zu / %zu joints as given / remeshed, %.4f of the diagonal apart\n",
              r.given.constraints.size(), r.remeshed.constraints.size(), r.given.joints.size(),
              r.remeshed.joints.size(), r.apart);
  EXPECT_EQ(r.given.constraints.size(), r.remeshed.constraints.size());
  EXPECT_LT(r.apart, 0.01);
}

TEST(ExtractSkeleton, LionJointsAgreeOnRemeshedPosesWithoutOnePosesCurvature) {
  // D leaves out the largest curvature change over the poses (ExtractOptions::curvature_outlier_poses = 1). On these
  // remeshings of the lion, with the largest change (0): 21 and 24 joints as given and remeshed, 0.0138 of the
  // diagonal apart; 21 and 23, 0.0113, without it. Since a chain's joints are placed together
  // (ExtractOptions::joint_chain_reach) 0.0121: here the remeshed tail has three joints against two as given, and
  // three spread over the tail sit farther from two than three at the score's maxima. With branch-root joints on
  // leaf branches only (ExtractOptions::branch_root_joints): 22 and 24, 0.0099; 22 and 22, 0.0070, before the
  // eighteenth session made D the mean change over the poses (the default now, ExtractOptions::curvature_change),
  // which gives 22 and 23, 0.0070. With a joint where a bone leaves the limb (ExtractOptions::bone_exit_radii),
  // the tail's joints agree: 23 and 23, 0.0059 (largest) and 0.0064 (mean); 0.0060 and 0.0065 with
  // FitJointsOptions::lambda 10. The test runs both rules.
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/lion-poses");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const test::GivenAndRemeshed s = test::given_and_remeshed(data, "lion");
  for (const auto change : {CurvatureChange::largest, CurvatureChange::mean}) {
    ExtractOptions o;
    o.score.curvature_change = change;
    const test::BothRuns r = test::extract_both(s, o);
    std::printf("lion, D as the %s change: %zu / %zu joints as given / remeshed, %.4f of the diagonal apart\n",
                change == CurvatureChange::mean ? "mean" : "largest", r.given.joints.size(),
                r.remeshed.joints.size(), r.apart);
    EXPECT_LT(r.apart, 0.0125);
  }
}

#endif

TEST(ExtractSkeleton, GenusOnePoseDoesNotCrash) {
  // A torus with a bump: the harmonic field's Reeb graph has a loop; extraction must cut it and report.
  const Mesh t = test::torus(2.0, 0.6, 96, 32);
  const std::vector<const Mesh*> poses{&t, &t};
  int warnings = 0;
  Reporter rep;
  rep.on_log = [&](LogLevel l, const std::string&) { warnings += l == LogLevel::warning; };
  try {
    const ExtractResult r = extract_skeleton(poses, 0, {}, rep);
    EXPECT_GE(r.poses[0].reeb_loops, 1);
    EXPECT_GE(warnings, 1);
  } catch (const Error& e) {
    SUCCEED() << "rejected with a typed error: " << e.what();
  }
}

}  // namespace
}  // namespace hskel
