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
#include <memory>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/mesh/mesh.h"
#include "hskel/reeb/reeb_graph.h"
#include "hskel/skeleton/extract_options.h"
#include "hskel/skeleton/fit_joints.h"
#include "hskel/skeleton/map_source.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

enum class JointKind {
  root,      // the source's end of the skeleton
  junction,  // where branches split
  joint,     // a detected joint along a branch
  tip        // an extremity's end
};
const char* to_string(JointKind kind);  // "root", "junction", "joint", "tip"

struct ExtractedJoint {
  std::string name;
  int parent = -1;        // joint index, -1 for the root
  JointKind kind = JointKind::joint;
  int branch = -1;        // canonical branch it lies on (its far end for junctions and tips)
  double isovalue = 0.0;  // value of f at the joint's isocurve (reference pose)
};

struct PoseReport {
  int source_vertex = -1;
  SourceMethod source_method = SourceMethod::given;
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
    // The corresponding isocurve (or limb section) in every pose, kProfileCurvePoints points evenly along it
    // (resample_isocurve): what a report draws coloured by D.
    std::vector<Eigen::MatrixX3d> curve;
  };
  static constexpr int kProfileCurvePoints = 24;
  std::vector<std::vector<ProfileSample>> branch_profile;
  std::vector<PoseReport> poses;
  std::string source_choice;                        // why the source was chosen, when it was chosen automatically
  std::vector<ReebGraph> reeb;                      // per pose
  std::vector<Eigen::VectorXd> f;                   // per pose harmonic function
  FitJointsResult fit;
  ExtractTimings timings;
  int reference = 0;                                // the reference pose
  // With ExtractOptions::keep_geometry, every pose's operators and geodesic solver (they point to the input meshes,
  // which must outlive them), for later stages such as build_rig; null otherwise.
  std::shared_ptr<const std::vector<PoseGeometry>> geometry;
};

// poses: N >= 2 meshes of one character; source_vertex: on poses[options.reference], or -1 to choose one
// automatically (choose_source; the reason is in source_choice and reported as an info line). Throws InvalidInput
// (bad options, fewer than 2 poses, a pose whose extremities cannot be matched: the message names the
// pose; when its source was mapped, it is mapped again from the tips of map_source.retry_samples samples first,
// with a warning when that succeeds), SolverFailure.
ExtractResult extract_skeleton(const std::vector<const Mesh*>& poses, int source_vertex,
                               const ExtractOptions& options = {}, const Reporter& reporter = silent_reporter());

}  // namespace hskel
