// End-to-end regressions on the benchmark's own remeshings (ctest label "regression"): each row takes a
// shared set, or some of its poses, remeshed exactly as `hskel benchmark --seed S --edge-jitter J` remeshes
// them (benchmark_edge_factors), extracts the skeleton from them and, for most rows, from the poses as given,
// and checks what a triangulation once broke. A row whose failure came from a mechanism that mends it runs
// again with that mechanism switched off (its ablation) and checks that the failure still shows there, so
// that the row keeps testing something. The measured history of these cases is in docs/tuning-log.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "hskel/eval/skeleton_metrics.h"
#include "hskel/skeleton/extract_skeleton.h"
#include "skeleton/two_runs.h"
#include "test_support.h"

namespace hskel {
namespace {

using test::BothRuns;
using test::GivenAndRemeshed;
using test::SourceChoice;

constexpr double kUnchecked = std::numeric_limits<double>::infinity();

// What a row's checks see: the set and its remeshing, and the runs (`given` is empty when the row runs the
// remeshed poses only).
struct Runs {
  const GivenAndRemeshed& s;
  const BothRuns& r;
};

// A check of one run, or of the run and its ablation; it writes what it measured to `out` (", name value").
using Check = std::function<void(const Runs&, std::ostream& out)>;
using AblationCheck = std::function<void(const Runs& with, const Runs& without, std::ostream& out)>;

struct RegressionCase {
  std::string name;   // the test's name
  std::string set;    // the shared set (load_shared_datasets), e.g. "cat", or "synthetic"
  std::string needs;  // a path under ../shared/data the set needs (the row is skipped without it); "": none
  unsigned seed = 1;  // the benchmark's --seed
  double edge_jitter = 0.1;   // the benchmark's --edge-jitter
  std::vector<size_t> poses;  // the poses taken, the first one the reference; empty: all
  SourceChoice source = SourceChoice::given;
  bool given_run = true;  // also extract from the poses as given (false: the remeshed poses only)
  std::function<void(ExtractOptions&)> options;  // the options changed from the defaults; empty: none

  // Expectations. With the run on the poses as given:
  bool same_joint_count = false;  // both runs have as many joints
  double max_apart = kUnchecked;  // mean_joints_apart of the two runs, fraction of the diagonal
  // On the remeshed poses:
  int extremities = -1;                  // the number of extremities; -1: unchecked
  double max_source_error = kUnchecked;  // each pose's source from the set's source (shared triangulation)
  double limb_tolerance = kUnchecked;    // expect_extremities_on_their_limbs' tolerance
  Check check;                           // the row's own; empty: none

  // Ablation: the same runs with one mechanism switched off, and what must fail there.
  std::string ablation;                         // what is switched off, e.g. "bone_exit_radii 0"
  std::function<void(ExtractOptions&)> ablate;  // applied after `options`
  AblationCheck ablation_shows;
};

void PrintTo(const RegressionCase& c, std::ostream* os) { *os << c.name; }

// A row on the set `set` remeshed as the benchmark's seed and edge jitter do, its other fields defaulted.
RegressionCase row(const std::string& name, const std::string& set, const std::string& needs, unsigned seed,
                   double edge_jitter = 0.1) {
  RegressionCase c;
  c.name = name;
  c.set = set;
  c.needs = needs;
  c.seed = seed;
  c.edge_jitter = edge_jitter;
  return c;
}

ExtractOptions row_options(const RegressionCase& c) {
  ExtractOptions o;
  if (c.options) c.options(o);
  return o;
}

void no_refinement(ExtractOptions& o) { o.refine.enabled = false; }

std::string fixed(double x, int digits = 4) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

BothRuns run(const RegressionCase& c, const GivenAndRemeshed& s, const ExtractOptions& o) {
  BothRuns r;
  r.remeshed = extract_skeleton(s.poses, s.remeshed_source, o);
  if (c.given_run) {
    r.given = extract_skeleton(s.given, s.given_source, o);
    r.apart = test::mean_joints_apart(r.given, r.remeshed, s.given);
  }
  return r;
}

// The joint counts and their distance ("23 / 22 joints as given / remeshed, 0.0080 of the diagonal apart").
std::string joints(const RegressionCase& c, const BothRuns& r) {
  if (!c.given_run) return std::to_string(r.remeshed.joints.size()) + " joints remeshed";
  return std::to_string(r.given.joints.size()) + " / " + std::to_string(r.remeshed.joints.size()) +
         " joints as given / remeshed, " + fixed(r.apart) + " of the diagonal apart";
}

long count_kind(const ExtractResult& x, JointKind kind) {
  return static_cast<long>(std::count_if(x.joints.begin(), x.joints.end(),
                                         [&](const ExtractedJoint& j) { return j.kind == kind; }));
}

// CD-J2J of a run on s's remeshed poses to the set's ground truth, as run_benchmark scores it.
double cd_j2j_to_truth(const GivenAndRemeshed& s, const ExtractResult& x) {
  std::vector<int> parent;
  for (const ExtractedJoint& j : x.joints) parent.push_back(j.parent);
  std::vector<Skeleton> predicted, truth;
  std::vector<double> diagonal;
  for (size_t i = 0; i < s.picked.size(); ++i) {
    predicted.push_back(skeleton_from_parents(x.positions[i], parent));
    truth.push_back(s.d.truth.at(s.picked[i]));
    diagonal.push_back(s.remeshed[i].bbox_diagonal());
  }
  return score_skeletons(predicted, truth, diagonal).cd_j2j;
}

// The symmetry groups of the two runs' extremities: each remeshed extremity is paired with the extremity as
// given nearest it on the reference, and a pair of remeshed extremities is in one group or not as their
// partners are.
struct GroupsCompared {
  int pairs = 0;     // pairs of remeshed extremities in one group (twins)
  int disagree = 0;  // pairs in one group on one run and not on the other
};

GroupsCompared compare_symmetry_groups(const Runs& x) {
  const ExtractResult &a = x.r.given, &b = x.r.remeshed;
  const size_t n = b.constraints.size();
  std::vector<size_t> same(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::RowVector3d p = x.s.remeshed[0].V().row(b.constraints[i].vertex);
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < a.constraints.size(); ++j) {
      const double dist = (x.s.given[0]->V().row(a.constraints[j].vertex) - p).norm();
      if (dist < best) best = dist, same[i] = j;
    }
  }
  GroupsCompared g;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const bool together = b.constraints[i].symmetry_group == b.constraints[j].symmetry_group;
      g.pairs += together;
      g.disagree +=
          together != (a.constraints[same[i]].symmetry_group == a.constraints[same[j]].symmetry_group);
    }
  return g;
}

std::vector<RegressionCase> cases() {
  std::vector<RegressionCase> t;
  {
    // The cat's tail has two peaks of its score; on this triangulation the higher one's flank tops the
    // smaller one within the suppression window, and the remeshed tail lost a joint. Where the tail curls,
    // its centres leave the bone that skips the joint, and the joint is added there
    // (ExtractOptions::bone_exit_radii).
    RegressionCase c = row("CatTailKeepsItsJointsSeed10", "cat", "sumner-deftransfer/cat-poses", 10);
    c.same_joint_count = true;
    c.max_apart = 0.0100;
    c.ablation = "bone_exit_radii 0";
    c.ablate = [](ExtractOptions& o) { o.placement.bone_exit_radii = 0.0; };
    c.ablation_shows = [](const Runs&, const Runs& without, std::ostream&) {
      EXPECT_EQ(without.r.given.joints.size(), without.r.remeshed.joints.size() + 1)
          << "the remeshed tail no longer loses a joint without bone_exit_radii";
    };
    t.push_back(c);
  }
  {
    // Remeshed, a cow's horn is about 1.5 edges in radius and the score reads its triangulation noise as
    // joints. The horn moves rigidly with the head, and a joint whose bend does not change over the poses
    // goes (ExtractOptions::rigid_bend_degrees): one per horn remeshed, none as given.
    RegressionCase c =
        row("CowHornsLoseTheirNoiseJointsSeed9", "cow", "hyperspectral-skinning-gt/cow-all", 9);
    c.max_apart = 0.0095;
    c.ablation = "rigid_bend_degrees 0";
    c.ablate = [](ExtractOptions& o) { o.placement.rigid_bend_degrees = 0.0; };
    c.ablation_shows = [](const Runs& with, const Runs& without, std::ostream&) {
      EXPECT_EQ(with.r.given.joints.size(), without.r.given.joints.size())
          << "no joint of the poses as given goes";
      EXPECT_EQ(with.r.remeshed.joints.size() + 2, without.r.remeshed.joints.size())
          << "one joint per horn goes";
      EXPECT_GT(without.r.apart, 0.0100) << "the horns' noise joints no longer move the joints apart";
    };
    t.push_back(c);
  }
  {
    // Along the Fox's head-to-neck branch the score is a broad bump whose highest point moves with the
    // triangulation; the neck joint goes at the bump's centre (ExtractOptions::plateau_fraction).
    RegressionCase c = row("FoxNeckJointAtItsPlateausCentreSeed2", "fox-run", "gltf-rigged/Fox.glb", 2);
    c.check = [](const Runs& x, std::ostream& out) {
      const double neck = test::neck_joints_apart(x.r, x.s.given);
      out << ", the neck joints " << fixed(neck) << " apart";
      EXPECT_LT(neck, 0.02);
    };
    c.ablation = "plateau_fraction 0";
    c.ablate = [](ExtractOptions& o) { o.placement.plateau_fraction = 0.0; };
    c.ablation_shows = [](const Runs& with, const Runs& without, std::ostream& out) {
      const double neck = test::neck_joints_apart(without.r, without.s.given);
      out << ", the neck joints " << fixed(neck) << " apart";
      EXPECT_GT(neck, 0.03)
          << "the neck joint no longer moves with the triangulation at the bump's highest point";
      EXPECT_LT(with.r.apart, without.r.apart);
    };
    t.push_back(c);
  }
  {
    // The cow's body and its two horn-and-ear pairs leave the head at nearly one value of f, in another order
    // on each triangulation. A short inner branch is collapsed, and the branch below it is measured from the
    // head's junction through it, so the head is one junction whichever part splits off first.
    RegressionCase c = row("CowHeadIsOneJunctionWhicheverOrderItsPartsSplitOffSeed1", "cow",
                           "hyperspectral-skinning-gt/cow-all", 1);
    c.max_apart = 0.0085;
    c.check = [](const Runs& x, std::ostream& out) {
      auto inner_branches = [](const ExtractResult& r) {
        return std::count_if(r.branches.begin(), r.branches.end(),
                             [](const std::vector<int>& l) { return l.size() > 1; });
      };
      const long a = count_kind(x.r.given, JointKind::junction),
                 b = count_kind(x.r.remeshed, JointKind::junction);
      out << ", junctions " << a << " / " << b << ", inner branches " << inner_branches(x.r.given) << " / "
          << inner_branches(x.r.remeshed);
      EXPECT_EQ(a, b);
    };
    t.push_back(c);
  }
  {
    // The lion's tail bends evenly: its score has two peaks on a plateau, at other places on another
    // triangulation. Its joints are placed together where the whole tail is best cut into straight stretches
    // (ExtractOptions::joint_chain_reach), and agree.
    RegressionCase c = row("LionTailJointsPlacedTogetherSeed3", "lion", "sumner-deftransfer/lion-poses", 3);
    c.max_apart = 0.0100;
    t.push_back(c);
  }
  {
    // The cheburashka's ears lie on either side of the paper's 5% tolerance in distance to the face as given
    // and remeshed, so groups by distance differ between the runs and an arm hangs off another branch. Groups
    // of mirror twins (ExtractOptions::twin_groups) are the same three pairs on both: ears, arms, feet.
    RegressionCase c = row("CheburashkaSymmetryGroupsAgreeSeed8", "cheburashka",
                           "hyperspectral-skinning-gt/cheburashka-all", 8);
    c.max_apart = 0.010;
    c.check = [](const Runs& x, std::ostream& out) {
      ASSERT_EQ(x.r.given.constraints.size(), x.r.remeshed.constraints.size());
      const GroupsCompared g = compare_symmetry_groups(x);
      out << ", " << x.r.remeshed.constraints.size() << " extremities, " << g.pairs << " twin pairs";
      EXPECT_EQ(g.disagree, 0) << "pairs of extremities grouped on one run and not on the other";
      EXPECT_EQ(g.pairs, 3) << "ears, arms, feet";
    };
    c.ablation = "twin_groups false";
    c.ablate = [](ExtractOptions& o) { o.constraints.twin_groups = false; };
    c.ablation_shows = [](const Runs&, const Runs& without, std::ostream& out) {
      ASSERT_EQ(without.r.given.constraints.size(), without.r.remeshed.constraints.size());
      const GroupsCompared g = compare_symmetry_groups(without);
      out << ", " << g.disagree << " pairs grouped on one run only";
      EXPECT_GT(g.disagree, 0) << "groups by distance no longer differ between the runs";
    };
    t.push_back(c);
  }
  {
    // The cheburashka's hands taper to a point. The tip margin measured in the arm's median radius
    // (ExtractOptions::pointed_tip_ratio) covers the taper, where the articulation change has a second peak
    // whose height against the arm joint's depends on the triangulation. Two seeds.
    for (const unsigned seed : {3u, 5u}) {
      RegressionCase c = row("CheburashkaPointedHandsAgreeSeed" + std::to_string(seed), "cheburashka",
                             "hyperspectral-skinning-gt/cheburashka-all", seed);
      c.max_apart = 0.0105;
      c.ablation = "pointed_tip_ratio 0";
      c.ablate = [](ExtractOptions& o) { o.score.pointed_tip_ratio = 0.0; };
      c.ablation_shows = [](const Runs& with, const Runs& without, std::ostream&) {
        EXPECT_GT(without.r.apart, with.r.apart + 0.001)
            << "the hands agree as well without the pointed tip's margin";
      };
      t.push_back(c);
    }
  }
  {
    // The benchmark's synthetic figure, whose joints are known. D as the mean curvature change over the poses
    // (ExtractOptions::curvature_change) does not pick up each remeshed pose's own noise, as the largest
    // change does.
    RegressionCase c =
        row("SyntheticFigureKeepsItsJointsWithTheMeanCurvatureChangeSeed1", "synthetic", "", 1);
    c.same_joint_count = true;
    c.max_apart = 0.002;
    c.check = [](const Runs& x, std::ostream& out) {
      const double cd = cd_j2j_to_truth(x.s, x.r.remeshed);
      out << ", CD-J2J to the truth " << fixed(cd) << " remeshed";
      EXPECT_LT(cd, 0.012);
    };
    // No ablation: with D as the largest change this remeshing no longer loses a joint.
    t.push_back(c);
  }
  {
    // horse-16's reference and pose 7, strongly jittered (40k and 15k faces). Pose 7's source was mapped
    // below its nose, from where the extremities did not match: its source must be at the nose and its
    // extremities must match (a pose whose extremities do not match has its source mapped again).
    RegressionCase c = row("HorseNoseOnAStronglyJitteredRemeshingSeed4Jitter03", "horse-16",
                           "sumner-deftransfer/horse-poses", 4, 0.3);
    c.poses = {0, 7};
    c.given_run = false;
    c.options = no_refinement;
    c.max_source_error = 0.03;
    c.check = [](const Runs& x, std::ostream& out) {
      out << ", largest extremity mismatch " << fixed(x.r.remeshed.poses[1].extremity_mismatch, 3);
      EXPECT_LT(x.r.remeshed.poses[1].extremity_mismatch, 0.5);
    };
    // No ablation: with ExtractOptions::source.retry off pose 7's source is at the nose all the same.
    t.push_back(c);
  }
  {
    // The cheburashka's face source mapped to the back of pose 2's round head, and the extremity assignment
    // then put both hands' constraints on one hand. Distances through the intrinsic Delaunay triangulation
    // map it onto the face, and two extremities on one limb are split up.
    RegressionCase c =
        row("CheburashkaSourceAndHandsSeed3", "cheburashka", "hyperspectral-skinning-gt/cheburashka-all", 3);
    c.poses = {0, 2};
    c.given_run = false;
    c.options = no_refinement;
    c.max_source_error = 0.05;
    c.limb_tolerance = 0.05;
    // No ablation: with ExtractOptions::source.correct_side off the source lands on the face all the same.
    t.push_back(c);
  }
  {
    // From the back of the cheburashka's round head the descriptors and the trilateration are about as good
    // as from its face, where poses 4 and 7 had their source. From the back every matched pair of extremities
    // is seen the other way round, so the source moves to the face (correct_source_side.h).
    RegressionCase c = row("SourceOnTheFaceNotTheBackOfTheHeadSeed3", "cheburashka",
                           "hyperspectral-skinning-gt/cheburashka-all", 3);
    c.poses = {0, 4, 7};
    c.given_run = false;
    c.options = no_refinement;
    c.max_source_error = 0.05;
    // No ablation: with ExtractOptions::source.correct_side off the sources land on the face all the same.
    t.push_back(c);
  }
  {
    // The cow's pose 2 raises its tail: its two hind hooves and its tail fit each of the three extremities
    // nearly as well, and the assignment cycled them. Their geodesic distances to the other extremities tell
    // them apart. A raised hoof's extremity lies a little off the reference's point on the same hoof, hence
    // 0.1.
    RegressionCase c =
        row("CowNearlyTiedExtremitiesSeed1Jitter05", "cow", "hyperspectral-skinning-gt/cow-all", 1, 0.5);
    c.poses = {0, 2};
    c.source = SourceChoice::automatic;
    c.given_run = false;
    c.options = no_refinement;
    c.extremities = 10;  // hooves, tail, horns, ears and udder
    c.limb_tolerance = 0.1;
    t.push_back(c);
  }
  {
    // A human's feet, seen from its head, its hands and each other, have an unclear orientation; their
    // geodesic distances to the hands, settled first, tell a straight assignment from a crossed one. With the
    // source chosen automatically the crane's hands are no twins on the reference, and were settled after the
    // feet, whose wrong sides they then followed. The samba's pose 3 has all its feet farther from the hands
    // than the reference's, where sums of absolute differences of the distances tie and squared ones do not.
    struct Human {
      std::string name, set;
      unsigned seed;
      double edge_jitter;
      std::vector<size_t> poses;
    };
    for (const Human& h : {Human{"CraneFeetAndHandsKeepTheirSideSeed3", "crane", 3, 0.1, {0, 1, 6}},
                           Human{"SambaFeetKeepTheirSideSeed4Jitter03", "samba", 4, 0.3, {0, 3}}}) {
      RegressionCase c = row(h.name, h.set, "vlasic-mesh-animation/" + h.set, h.seed, h.edge_jitter);
      c.poses = h.poses;
      c.source = SourceChoice::automatic;
      c.given_run = false;
      c.options = no_refinement;
      c.extremities = 4;  // feet and hands
      c.limb_tolerance = 0.05;
      t.push_back(c);
    }
  }
  return t;
}

class ExtractionRegression : public ::testing::TestWithParam<RegressionCase> {};

// The measured values, printed on one line when the test ends (also when an ASSERT ends it).
struct MeasuredLine {
  std::ostringstream out;
  ~MeasuredLine() { std::printf("%s\n", out.str().c_str()); }
};

TEST_P(ExtractionRegression, OnTheBenchmarksRemeshing) {
  const RegressionCase& c = GetParam();
  if (!c.needs.empty()) {
    HSKEL_REQUIRE_SHARED(needed, c.needs);
  }
  const GivenAndRemeshed s =
      test::benchmark_remeshing(test::shared_data(""), c.set, c.seed, c.edge_jitter, c.poses, c.source);
  MeasuredLine measured;
  std::ostream& line = measured.out;
  line << c.name << " (" << c.set << ", seed " << c.seed << ", edge jitter " << c.edge_jitter << "): ";
  BothRuns r;
  ASSERT_NO_THROW(r = run(c, s, row_options(c)));
  line << joints(c, r);
  const Runs with{s, r};

  if (c.given_run) {
    if (c.same_joint_count) {
      EXPECT_EQ(r.given.joints.size(), r.remeshed.joints.size());
    }
    EXPECT_LT(r.apart, c.max_apart);
  }
  if (c.extremities >= 0) {
    line << ", " << r.remeshed.constraints.size() << " extremities";
    ASSERT_EQ(r.remeshed.constraints.size(), static_cast<size_t>(c.extremities));
  }
  if (c.max_source_error < kUnchecked) {
    ASSERT_GE(s.given_source, 0) << "a source error needs the source as given";
    line << ", sources";
    for (size_t i = 1; i < s.picked.size(); ++i) {
      const Mesh& given = *s.given[i];
      const double error =
          (s.remeshed[i].V().row(r.remeshed.poses[i].source_vertex) - given.V().row(s.given_source)).norm() /
          given.bbox_diagonal();
      line << " " << fixed(error) << " (" << to_string(r.remeshed.poses[i].source_method) << ")";
      EXPECT_LT(error, c.max_source_error) << "pose " << s.picked[i];
    }
    line << " of the diagonal from the set's";
  }
  if (c.limb_tolerance < kUnchecked)
    test::expect_extremities_on_their_limbs(s.d, s.picked, s.remeshed, r.remeshed, c.name, c.limb_tolerance);
  if (c.check) c.check(with, line);

  if (c.ablate) {
    ExtractOptions o = row_options(c);
    c.ablate(o);
    BothRuns off;
    ASSERT_NO_THROW(off = run(c, s, o));
    line << "; with " << c.ablation << ": " << joints(c, off);
    c.ablation_shows(with, Runs{s, off}, line);
  }
}

INSTANTIATE_TEST_SUITE_P(BenchmarkSeeds, ExtractionRegression, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<RegressionCase>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace hskel
