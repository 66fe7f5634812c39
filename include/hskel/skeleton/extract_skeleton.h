// Skeleton extraction from example poses (SPEC stages 1-7, paper §3). `extract_skeleton` runs:
//   1. source point on every pose (map_source.h)                                        timings.map_source
//   2. the reference's boundary constraints, the same on every pose, extremities matched  timings.harmonic
//   3. harmonic function per pose
//   4. Reeb graph per pose, its key-node tree, the topological filter (skeleton_tree.h)   timings.reeb
//   5. isocurve correspondence by isovalue and branch, refined by ∫K dl in a window      timings.joints
//      (leaf branches: limb sections, level sets of the distance from the limb's tip, limb_sections.h; the
//      root and the tips at the centres of the source's and the extremities' caps)
//   6. joints: local maxima of D(i) = max_k |∫H/∫dl (pose k) - ∫H/∫dl (reference)| along each branch, shared
//      by symmetric branches, placed at the branch's bends (place_at_kinks.h), one more where a bone leaves its
//      limb (worst_exiting_bone.h); key nodes (source end, junctions, tips) are joints; angle filter
//   7. refinement with equal bone lengths (fit_joints.h)                                  timings.optimise
// Poses with different triangulations are never assumed to correspond vertex by vertex, except through the
// identical-connectivity fast path, which is checked: such a pose takes the reference's source and extremities
// by index, and everything else (distances included) from its own surface, as the general path does.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/mesh/mesh.h"
#include "hskel/reeb/reeb_graph.h"
#include "hskel/skeleton/fit_joints.h"
#include "hskel/skeleton/map_source.h"

namespace hskel {

struct ExtractOptions {
  int reference = 0;                      // index of the reference pose
  // Optional explicit source vertex per pose (empty, or one entry per pose; -1 = map it from the reference). The
  // reference's entry, when >= 0, is its source (an error when another source vertex is passed as well).
  std::vector<int> pose_sources;
  HarmonicFieldOptions harmonic;          // boundary constraints (on the reference)
  MapSourceOptions map_source;
  ReebGraphOptions reeb;                  // num_levels = 200 by default
  // Extremity matching (different triangulations): largest accepted relative mismatch of the geodesic
  // distance to the source and of the distance descriptor.
  double max_extremity_mismatch = 0.5;
  // Isocurve correspondence: search +-curvature_window uniform levels for the best ∫K dl match.
  int curvature_window = 2;
  // Leaf branches (limbs) use limb sections, the level sets of the geodesic distance from their extremity, every
  // limb_section_step * sqrt(area), instead of the isocurves of f (limb_sections.h: the isocurves of f miss the
  // part of a limb next to the body); false: the paper's isocurves everywhere.
  bool limb_sections = true;
  double limb_section_step = 0.004;
  // A limb's sections reach the farthest point from its tip of its loop of f limb_saddle_offset uniform level
  // spacings ((max f - min f) / levels) past the value of its split saddle (the median over the poses), and go on
  // towards the body while their radius stays within (1 + limb_growth) of the radius there. 0: the limb's first
  // isocurve of f common to every pose instead, as before: that level moved by up to a spacing with the
  // triangulation, and the loops of f next to a saddle move fast with the value (a lion's front leg: the
  // farthest point 72 and 57 section steps from the paw on the poses as given and remeshed). Measured over
  // remeshing seeds 1-3 (docs/benchmarks.md, eighth session), 0 -> 1.5: mean triangulation invariance of the ten
  // real sets 0.0117 -> 0.0110, synthetic figure 0.0021 -> 0.0013.
  double limb_saddle_offset = 1.5;
  // The radius there is the median over the poses of each one's (limb_section_ends in limb_sections.h), not each
  // pose's own. Measured over remeshing seeds 1-5 (docs/benchmarks.md, sixteenth session): the synthetic figure's
  // CD-J2J 0.0115 / 0.0124 -> 0.0095 / 0.0095 as given / remeshed, the cheburashka's triangulation invariance
  // 0.0105 -> 0.0094, the mean of the ten real sets 0.0071 -> 0.0070.
  double limb_growth = 0.25;
  // Joint detection along each branch, parameterised by arc length s (the path of isocurve centres on the
  // reference) in units of sqrt(area), so that it depends neither on how f spreads its levels nor on the
  // triangulation. The score of an isocurve is
  //   S = D / max D  +  A / articulation_scale
  // with D the paper's mean-curvature change and A the articulation change: the largest angle, over the
  // poses, between the centre path's direction after the isocurve and the reference's, once the directions
  // before it are aligned (windows of articulation_window local radii on each side). Rigid parts have
  // A ~ 0 whatever their pose; D alone is weak on lean limbs whose skin barely creases at a joint.
  // Maxima of the smoothed S above joint_threshold, at least `suppression` apart, are joints; isocurves
  // within end_margin local radii (radius = length / 2 pi) of a branch end are ignored, since the caps and
  // junctions change shape from pose to pose whatever the articulation. The margin's edge is tapered: S is
  // multiplied by a smooth step from 0 at end_margin - end_margin_taper radii from the nearer end to 1 at
  // end_margin + end_margin_taper (0: a hard edge). On a short, thick branch the margins leave a narrow window,
  // and with a hard edge a peak of S next to it was a joint or not depending on which side a triangulation put it
  // (the cat's spine). Measured over remeshing seeds 1-3: mean triangulation invariance of the ten shared sets
  // 0.0097 -> 0.0092 (cat 0.0137 -> 0.0104, no set worse); CD-J2J against truth unchanged but for the remeshed
  // cheburashka's, 0.0590 -> 0.0594. A taper of 0.5 gave 0.0093.
  // With curvature_change = largest (below), D at an isocurve is the largest change over the poses but for the
  // curvature_outlier_poses largest (kept while at least two changes are left; 0: the paper's largest change). One
  // pose's curvature can change without any articulation: on a pose of its own triangulation whose source or
  // extremity sits elsewhere, the sections are cut elsewhere. A joint that bends in one pose only is still found by
  // A, the largest articulation change.
  // Measured over remeshing seeds 1-3 (docs/benchmarks.md, tenth session), 0 -> 1: mean triangulation invariance
  // of the ten shared sets 0.0084 -> 0.0081 (lion 0.0141 -> 0.0124, wolf 0.0074 -> 0.0067, no set worse by more
  // than 0.0002), synthetic figure 0.0012 -> 0.0015; CD-J2J against truth equal or lower (Fox 0.0401 -> 0.0391,
  // synthetic 0.0123 -> 0.0116).
  int curvature_outlier_poses = 1;
  // How D combines the poses' curvature changes at an isocurve: their mean, or the largest as above (the paper's
  // rule, with curvature_outlier_poses). Each pose of its own triangulation carries its own noise in the mean
  // curvature (even smoothed: measured on the wolf's hind paws, benchmark seed 1, D 0.08-0.17 of the largest D
  // remeshed against 0.001-0.003 as given), and the largest of N - 1 noisy changes grows with N, while a joint's
  // crease changes the curvature in most poses that bend it. A joint that bends in one pose only is found by the
  // articulation change A, the largest over the poses. Measured over the benchmark's seeds 1-5 (docs/benchmarks.md,
  // eighteenth session), largest -> mean: mean triangulation invariance of the ten real sets 0.0065 -> 0.0064, runs
  // over 1% 2 -> 1 of 50 (the wolf's seed 1 0.0108 -> 0.0094); lion 0.0059 -> 0.0047, samba 0.0048 -> 0.0046,
  // synthetic figure 0.0015 -> 0.0010; wolf 0.0077 -> 0.0080 (seed 4 0.0055 -> 0.0080), horse-gallop 0.0039 ->
  // 0.0042; CD-J2J to the truth within 0.0001. The mean without the curvature_outlier_poses largest: lion 0.0051,
  // wolf 0.0085; the median: lion 0.0065, wolf 0.0085.
  enum class CurvatureChange { mean, largest };
  CurvatureChange curvature_change = CurvatureChange::mean;
  // D compares the mean curvature H smoothed by one implicit heat step at the scale curvature_smoothing x
  // sqrt(area) (heat_smooth.h; 0: the per-vertex H). The discrete H carries noise at the mesh's own scale: poses
  // sharing one triangulation share it, and their D is nearly free of it, but poses of their own triangulations
  // do not (measured on the cow's three poses, benchmark seed 1: the median D over all isocurves 0.0007 as given,
  // 0.011 remeshed). Measured over the benchmark's seeds 1-5 (docs/benchmarks.md, seventeenth session), 0 -> 0.01:
  // mean triangulation invariance of the ten real sets 0.0070 -> 0.0067 (samba 0.0069 -> 0.0052, horse-gallop
  // 0.0045 -> 0.0039, wolf 0.0084 -> 0.0077; cheburashka 0.0094 -> 0.0096, synthetic figure 0.0010 -> 0.0015), CD-J2J
  // to the truth within 0.0002; 0.005 and 0.02 both gave 0.0069.
  double curvature_smoothing = 0.01;
  double smoothing = 0.012;
  double end_margin = 1.5;
  double end_margin_taper = 0.75;
  // On a pointed limb, whose tip's section (its last) has a radius under pointed_tip_ratio times the limb's median
  // radius (a horn, a tapering hand), the margin at the tip is measured in the larger of the local and the median
  // radius (end_margins.h): in local radii alone it never covers a cone, where the distance to the tip over the
  // radius is constant. 0: local radii everywhere. Pointed at 0.25 (measured, tip / median radius): the cow's horns
  // and one ear (0.09-0.10), the cheburashka's hands (0.06-0.07); not the lion's tail (0.41) nor any leg (0.5-1.2).
  // For every limb instead, the lion's tapering tail lost 2 joints (triangulation invariance 0.0059 -> 0.0075).
  // Measured over the benchmark's seeds 1-5 (docs/benchmarks.md, eighteenth session), 0 -> 0.25: mean triangulation
  // invariance of the ten real sets 0.0067 -> 0.0065, runs over 1% 4 -> 2 of 50; cheburashka 0.0096 -> 0.0082
  // (seeds 3 and 5 0.0113 / 0.0111 -> 0.0097 / 0.0097, CD-J2J to the truth remeshed 0.0589 -> 0.0575), samba
  // 0.0052 -> 0.0048, cow 0.0085 -> 0.0088, the other sets unchanged.
  double pointed_tip_ratio = 0.25;
  double suppression = 0.08;
  double joint_threshold = 0.3;
  // On a branch cut by isocurves of f rather than limb sections (a head's, a neck's, a body's), each maximum of the
  // score moves to the centre of its plateau: the mean arc length of the run around it where the score is within
  // plateau_fraction of its own (plateau_centres.h). A neck that bends evenly gives a broad bump whose highest point
  // moves with the triangulation (the Fox's, seed 8: peaks at isovalues 0.425 as given and 0.395 remeshed on one
  // bump, its joints 0.035 of the diagonal apart). Measured over the benchmark's seeds 1-15 (docs/benchmarks.md,
  // twenty-sixth session), 0 -> 0.2: the mean triangulation invariance of the ten real sets 0.00590 -> 0.00581,
  // runs over 1% 2 -> 1 of 150 (the Fox's seed 13 0.0105 -> 0.0095), the samba 0.0047 -> 0.0038 (seed 14: its neck
  // joints 0.031 -> 0.008 apart), the Fox 0.0083 -> 0.0078, the wolf 0.0079 -> 0.0081, the crane 0.0031 -> 0.0036;
  // CD-J2J to the truth within 0.0005 (the synthetic figure 0.0094 -> 0.0097 as given). The arc lengths weighted by
  // their score's height above the level: 0.00579, 2 over (the Fox's seed 13 0.0100); 0.1 or 0.3 with those
  // weights: 0.00584 and 0.00595 (the crane 0.0049). 0: off.
  double plateau_fraction = 0.2;
  double articulation_window = 2.0;
  // On a limb (a leaf branch cut by limb sections) the window after an isocurve, towards the tip, may be as short
  // as articulation_tip_window times articulation_window (1: full windows on both sides). A limb's last stretch
  // is its cap (a hand, a paw), rigid, so a shorter stretch of it still gives its direction, and a joint that
  // bends under two local radii from the cap was seen by D alone: a cheburashka's arm joint near its hand was
  // found on some triangulations and not on others (D there changes with which of the hand's near-equal Poisson
  // maxima is its extremity). The window before (towards the body) and the windows on inner branches, whose far
  // end is a junction, are kept whole. Measured over the benchmark's seeds 1-3 (docs/benchmarks.md, thirteenth
  // session), 1 -> 0.75: mean triangulation invariance of the ten real sets 0.0075 -> 0.0073 (cheburashka
  // 0.0136 -> 0.0119, cat 0.0095 -> 0.0091, Fox 0.0083 -> 0.0081; no set worse), CD-J2J to the truth
  // cheburashka 0.0647 -> 0.0572 as given, the rest within 0.0008. 0.75 on inner branches too: Fox 0.0089,
  // lion 0.0090; 0.6: lion 0.0111.
  double articulation_tip_window = 0.75;
  double articulation_scale_degrees = 60.0;
  // A joint found at a maximum of S is then placed where its branch bends: within +-joint_kink_reach (arc
  // length / sqrt(area)) of the maximum, at the isocurve that splits the centre path between its neighbouring
  // joints (or the branch's ends) into the two stretches nearest to straight lines, summed over the poses and the
  // symmetric branches. S is a maximum over the poses of per-isocurve terms, so its peak moves with the
  // triangulation's noise; the split weighs every centre of both stretches. Measured over three remeshings
  // (benchmark seeds 1-3): synthetic figure CD-J2J to the truth 0.0140 -> 0.0115 (poses as given), 0.0155 ->
  // 0.0142 (remeshed); mean triangulation invariance of the ten real sets 0.0143 -> 0.0138. 0: off.
  double joint_kink_reach = 0.02;
  // On a branch with two or more joints they are placed together (place_at_kinks.h), each within
  // +-joint_chain_reach of its maximum: the joints of a chain share their stretches, and along a chain that bends
  // evenly (the lion's tail) the score's maxima are peaks on a plateau, at other places on another triangulation.
  // Measured over the benchmark's seeds 1-3 against each joint placed on its own within joint_kink_reach: mean
  // triangulation invariance of the ten real sets 0.0081 -> 0.0076 (lion 0.0121 -> 0.0100, horse-16 0.0051 ->
  // 0.0037, samba 0.0087 -> 0.0073; wolf 0.0067 -> 0.0071), CD-J2J to the truth within 0.0005 (synthetic
  // unchanged). 0.04 (with 0.04 for single joints too): lion 0.0106; 0.08: lion 0.0090 but horse-16 0.0048.
  // 0: a chain's joints stay at their maxima.
  double joint_chain_reach = 0.06;
  // Where, after that placement, a bone leaves its limb in some pose, the chain gets one more joint and is placed
  // again (worst_exiting_bone.h): a stretch between two joints (or a branch end) whose centres lie more than
  // bone_exit_radii local radii from the segment between its ends, in a pose, is split where the larger deviation of
  // its halves is least, if that brings both within bone_exit_split_radii (a kink, which one joint straightens;
  // along a tail that curls evenly no single place does, and where a split would go changes with the
  // triangulation) and the bend there varies by at least bone_exit_bend_range_degrees over the poses (a horn curves
  // but moves with the head: 6 degrees on the cow's); up to 4 times per branch. It recovers a score peak that a
  // higher peak's flank hides on one triangulation and not on another. Measured on the benchmark's seeds 1-15
  // (docs/benchmarks.md): runs over 1% of the diagonal 7 -> 4 of 150, the cat 0.0092 -> 0.0086 (seeds 7, 10 and
  // 12 0.0111 / 0.0115 / 0.0113 -> under 0.0090, its tail's fourth joint), the mean of the ten real sets 0.0061 both
  // (the lion 0.0044 -> 0.0048, horse-16 0.0036 -> 0.0037, the Fox 0.0082 -> 0.0083); CD-J2J to the truth the same
  // but the Fox remeshed (0.0398 -> 0.0395). At --edge-jitter 0.3 (seeds 1-4): mean 0.0068 -> 0.0069, runs over 1%
  // 7 -> 8 (the cat's seed 4: its tail's base leaves at 1.17 radii remeshed, under 1.15 as given). Without the
  // split bound, a bend range of 17 degrees: 5 of 150 over, and at jitter 0.3 the mean 0.0071. 0: off.
  double bone_exit_radii = 1.15;
  double bone_exit_split_radii = 0.5;
  double bone_exit_bend_range_degrees = 10.0;
  // Then a limb's joint is dropped where the limb does not bend: where the angle between the principal axes of the
  // centres on either side of it, up to its neighbouring joints, varies by less than rigid_bend_degrees over the
  // poses (drop_rigid_joints.h; the least bending first, its neighbours measured again). On a thin limb the score
  // reads the triangulation's noise (a remeshed cow's horn, 1.5 edges in radius, got 3 joints against 1 as given);
  // over tens of sections the axes do not (the horn's middle joint: 3.6 degrees). Only limbs: a neck's or a spine's
  // stretches reach into the body, and on every branch the horse's gallop kept a neck joint on one run only (its bend
  // 4.5 degrees off the reference's as given, 7 remeshed; the gallop 0.0036 -> 0.0041). Measured over the benchmark's
  // seeds 1-15 (docs/benchmarks.md, twenty-fifth session), 0 -> 6: runs over 1% of the diagonal 4 -> 2 of 150, the
  // mean of the ten real sets 0.00601 -> 0.00590, the cow 0.0081 -> 0.0070 (its seeds 9 and 14 0.0110 / 0.0117 ->
  // 0.0085 / 0.0067) and its CD-J2J to the truth remeshed 0.0608 -> 0.0602; no other set's invariance changes (the
  // Fox's CD-J2J remeshed 0.0396 -> 0.0397). At --edge-jitter 0.3 (seeds 1-4): the mean 0.0068 -> 0.0066, runs over
  // 1% 7 -> 6 of 40, the cow 0.0083 -> 0.0057; at 0.5: 0.0072 -> 0.0069, 6 -> 4, the cow 0.0095 -> 0.0063. The
  // cheburashka's wrists bend by 7.8 degrees over its poses as given, and 8 degrees drops them there: its invariance
  // 0.0074 -> 0.0108 (11 of its 15 runs over 1%), its CD-J2J to the truth as given 0.0571 -> 0.0648. 0: off.
  double rigid_bend_degrees = 6.0;
  // Every leaf branch (a limb) leaving a junction gets a joint at its first corresponding isocurve (a hip, a
  // shoulder); the angle filter drops it where the limb goes straight on. An inner branch (a spine, a neck) gets
  // none: its first isocurve lies just past its junction, which is a joint already, and a joint there made the
  // angle filter decide on a bone a fraction of the body's radius long (measured: the cheburashka's chest, 0.037 of
  // sqrt(area) past its junction against a body radius of 0.25, smallest angle 160.9 degrees as given and 156.5-157.2
  // on remeshings, so dropped on one and kept on the others, 0.037-0.055 of the diagonal from any joint of the other
  // run). Measured over the benchmark's seeds 1-3 (docs/benchmarks.md, thirteenth session), every branch -> leaf
  // branches only: mean triangulation invariance of the ten real sets 0.0073 -> 0.0069 (lion 0.0087 -> 0.0075, cat
  // 0.0091 -> 0.0084, horse-gallop 0.0044 -> 0.0039, cheburashka 0.0119 -> 0.0110; cow 0.0071 -> 0.0072, Fox
  // 0.0081 -> 0.0082), on the held-out seeds 4 and 5 0.0079 -> 0.0074; CD-J2J to the truth within 0.0005 but for
  // the cheburashka's remeshed runs on seeds 4 and 5 (0.0582 -> 0.0606).
  bool branch_root_joints = true;
  // An inner branch shorter than junction_merge times the body's radius there (the local radius of the parent
  // branch's last isocurve) is collapsed: its junctions are one joint. Its length is measured along its axis,
  // through its isocurves' centres (median over the poses). Below a collapsed branch, both are measured from the
  // junction the branch then hangs from, through the collapsed branches: the order in which parts that leave a
  // body at nearly one value of f split off does not decide which junctions are one.
  double junction_merge = 1.0;
  // A junction sits where its branches' axes meet, but at most junction_reach times the body's radius from its
  // Reeb-graph node: axes nearly parallel (legs below a spine) meet anywhere along them. Measured on the
  // synthetic figure (5 poses): chest and pelvis before refinement 0.012-0.059 -> 0.002-0.020 of the diagonal.
  double junction_reach = 0.75;
  // A valence-2 joint whose bones make an angle above this in every pose is dropped (paper: 160 degrees).
  double angle_threshold_degrees = 160.0;
  // Extremities whose geodesic-distance descriptors (distance_quantiles on the reference) differ by less than this
  // (relative) are mirror twins: one symmetry group (twin_groups), and their leaf branches share their joints.
  double mirror_tolerance = 0.05;
  // Symmetry groups (the extremities sharing a boundary value): true, the mirror twins, each pair a group and
  // every other extremity alone, twins' distances to the source within twin_distance_tolerance (relative) of each
  // other (group_mirror_twins.h); false, the paper's, every extremity within harmonic.symmetry_tolerance of a
  // group's nearest member (find_extremities).
  bool twin_groups = true;
  double twin_distance_tolerance = 0.1;
  bool refine = true;                     // stage 7
  // Poses are processed on up to this many threads (0 = all cores); the reporter is only called from the
  // calling thread.
  int threads = 0;
  FitJointsOptions fit;

  bool is_valid(std::string* why) const;
};

struct ExtractedJoint {
  std::string name;
  int parent = -1;        // joint index, -1 for the root
  std::string kind;       // "root", "junction", "joint", "tip"
  int branch = -1;        // canonical branch it lies on (its far end for junctions and tips)
  double isovalue = 0.0;  // value of f at the joint's isocurve (reference pose)
};

struct PoseReport {
  int source_vertex = -1;
  std::string source_method;
  double source_error = 0.0;            // relative descriptor error of the mapped source
  std::vector<int> extremity_vertices;  // constraint vertices, in the reference's order
  double extremity_mismatch = 0.0;      // largest relative mismatch of the matched extremities
  int reeb_nodes = 0, reeb_key_nodes = 0, reeb_loops = 0;
  int contracted_branches = 0;          // removed by the topological filter
  int excluded_vertices = 0;            // vertices outside the source's component (small shells)
};

struct ExtractTimings {
  double map_source = 0, harmonic = 0, reeb = 0, joints = 0, optimise = 0, total = 0;
};

struct ExtractResult {
  std::vector<ExtractedJoint> joints;
  std::vector<Eigen::MatrixX3d> positions;          // per pose, #J by 3, after refinement
  std::vector<Eigen::MatrixX3d> initial_positions;  // per pose, #J by 3, on the Reeb graph
  Eigen::VectorXd bone_length;                      // per joint: bone to its parent (0 for the root)
  double bone_length_spread = 0.0;                  // max over bones of (max - min) / mean across poses
  std::vector<Extremity> constraints;               // the reference's boundary constraints
  std::vector<std::vector<int>> branches;           // canonical branches by leaf set (extremity indices)
  std::vector<int> branch_parent;
  // Per branch, the mean-curvature change along it, per corresponding isocurve from the root side.
  struct ProfileSample {
    double isovalue = 0.0;  // on the reference
    double arc = 0.0;       // arc length along the branch / sqrt(area)
    double D = 0.0;         // smoothed D
    double A = 0.0;         // smoothed articulation change, degrees
    double score = 0.0;     // smoothed S
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  // isocurve centre on the reference
  };
  std::vector<std::vector<ProfileSample>> branch_profile;
  std::vector<PoseReport> poses;
  std::string source_choice;                        // why the source was chosen, when it was chosen automatically
  std::vector<ReebGraph> reeb;                      // per pose
  std::vector<Eigen::VectorXd> f;                   // per pose harmonic function
  FitJointsResult fit;
  ExtractTimings timings;
};

// poses: N >= 2 meshes of one character; source_vertex: on poses[options.reference], or -1 to choose one
// automatically (choose_source; the reason is in source_choice and reported as an info line). Throws InvalidInput
// (bad options, fewer than 2 poses, a pose whose extremities cannot be matched: the message names the
// pose; when its source was mapped, it is mapped again from the tips of map_source.retry_samples samples first,
// with a warning when that succeeds), SolverFailure.
ExtractResult extract_skeleton(const std::vector<const Mesh*>& poses, int source_vertex,
                               const ExtractOptions& options = {}, const Reporter& reporter = silent_reporter());

}  // namespace hskel
