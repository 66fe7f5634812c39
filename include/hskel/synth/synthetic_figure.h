// Synthetic articulated figure with known joints, the unit-test workhorse (issue 2, item 6).
//
// The character is the zero level set of a smooth union (polynomial smooth-min) of capsules, one capsule
// per bone of a known skeleton: a spine, a neck and head, and 2-4 limbs with 2-3 bones each. A pose rotates
// the bones about their parent joints by known angles (forward kinematics from the rest skeleton), and
// every pose is meshed on its own (its own grid resolution and offset), so the poses have different vertex
// counts and triangulations, as the paper's remeshed inputs do. Ground-truth joint positions are exact.
//
// Layout (rest pose, pose 0): height ~1.2, y up, the figure faces +z and is symmetric about the plane x = 0.
// Joints, in this order: "pelvis" (root, y = 0.5), "chest" (spine: the torso capsule pelvis-chest, radius
// 0.12), "neck", "head" (the neck capsule neck-head), then per limb its joints from the body outwards:
// legs "leg_l_hip", "leg_l_knee" [, "leg_l_ankle"], then "leg_r_...", from the pelvis (left = +x);
// with 4 limbs the arms "arm_l_shoulder", "arm_l_elbow" [, "arm_l_wrist"], "arm_r_..." from the chest;
// with 3 limbs a tail "tail_base", "tail_mid" [, "tail_distal"] from the back of the pelvis, pointing -z on
// the symmetry plane. The head is a capsule from "head" pointing forward and up; its far surface point is
// tip 0, "head_tip" (the "nose", a protrusion on the symmetry plane). Every limb is a chain of
// bones_per_limb thin capsules (radius 0.055-0.06, bone length 0.25 with 2 bones, 0.2 with 3) whose last
// bone ends in a surface tip "<limb>_tip". Limb roots (hips, shoulders, tail base) and the neck joint are
// rigid offsets inside the torso; the other bones rotate about their parent joint.
//
// Implicit surface: phi(x) = smooth_min over capsules of (distance to the bone segment - bone radius), with
// the polynomial smooth minimum of blend radius 0.04 (below the limb radius: straight limbs stay cylinders,
// limbs stay separate; the joint bulge is at most blend/4). Every joint is inside (phi <= -radius).
//
// Poses: pose k >= 1 rotates every non-rigid bone about its parent joint by an angle in
// [0.25, 1] * max_bend_degrees * s (s = 1 for limbs, 0.4 for the spine and head, 0.5 for the neck) about a
// random axis perpendicular to the bone (or, with hinge_joints, about the anatomical hinge axis for knees,
// elbows, ankles, wrists and tail joints). The angles come from std::mt19937(seed) through a portable
// uniform mapping. A pose in which two capsules that do not share a joint come closer than 0.07 (surface
// gap; for a limb's first bone, its part clear of the torso), a limb's first joint comes that close to the
// torso, or a limb leaves the torso at less than 30 degrees from its surface, is rejected and redrawn (after
// every 200 rejections the angles are scaled by 0.8), so limbs never touch each other or the body.
//
// Meshing: each pose is meshed on its own grid (cell = cell_size * (1 + cell_jitter * u), a random origin
// shift, over the capsules' bounding box padded by 2 cells) by marching tetrahedra with tangential relaxation
// (hskel/synth/marching_tetrahedra.h). A pose whose mesh is not a single closed genus-0 manifold without
// degenerate or folded-over faces (a coarse grid can cut a thin limb or bridge a narrow gap) is re-meshed
// with a cell 15% smaller, up to 6 times; SyntheticPose::cell_size records the cell actually used. At the
// default cell the smallest triangle angle is typically 17-20 degrees.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

struct SyntheticFigureOptions {
  int num_limbs = 4;               // 2..4: legs first; 4 = two legs and two arms, 3 = two legs and a tail
  int bones_per_limb = 2;          // 2..3 bones per limb (so 1..2 interior joints per limb)
  int num_poses = 4;               // >= 1; pose 0 is the rest pose
  double max_bend_degrees = 50.0;  // largest joint rotation used in poses 1..N-1
  double cell_size = 0.03;         // meshing grid cell, in units of the figure height (~1); smaller = finer
  double cell_jitter = 0.25;       // each pose uses cell_size * (1 + jitter * u), u in [-1, 1] from the seed
  unsigned seed = 1;               // fixes pose angles and per-pose grids (poses do not depend on cell_size)
  bool hinge_joints = false;       // false: every joint bends about a random axis perpendicular to its
                                   // bone; true: knees, elbows, ankles, wrists and tail joints bend about
                                   // a fixed hinge axis, the spine and head nod about x (hips, shoulders
                                   // and the neck stay ball joints)
  int relax_iterations = 8;        // mesher smoothing rounds (0 = raw marching tetrahedra with slivers,
                                   // for debugging the mesher only)

  // Ranges: num_limbs 2..4, bones_per_limb 2..3, num_poses 1..1000, max_bend_degrees [0, 90],
  // cell_size [0.008, 0.05], cell_jitter [0, 0.5] with cell_size * (1 + cell_jitter) <= 0.0625 (coarser
  // grids do not resolve the neck and limbs), relax_iterations 0..100.
  bool is_valid(std::string* why) const;
};

// A bone's capsule in one pose: the points within `radius` of the segment [a, b].
struct SyntheticCapsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct SyntheticPose {
  Mesh mesh;                // closed, genus-0, manifold
  Eigen::MatrixX3d joints;  // #J by 3 joint positions in this pose (row j = joint j)
  Eigen::MatrixX3d tips;    // #T by 3 surface points at the extremities (head tip first, then limb tips)
  Eigen::MatrixX3d ends;    // #T by 3 the end of each tip's last bone (its capsule's end: a rig's end joint)
  int source_vertex = -1;   // mesh vertex nearest the head tip (the "nose")
  std::vector<SyntheticCapsule> capsules;  // the capsules whose smooth union is this pose's surface
  double cell_size = 0.0;                  // grid cell actually used to mesh this pose
};

struct SyntheticFigure {
  std::vector<std::string> joint_names;  // e.g. "pelvis", "chest", "neck", "head", "leg_l_hip", ...
  std::vector<int> parents;              // parent joint index per joint, -1 for the root
  std::vector<std::string> tip_names;    // "head_tip", "leg_l_tip", ...
  std::vector<int> tip_joints;           // per tip, the joint its last bone starts from
  std::vector<SyntheticPose> poses;
  double blend_radius = 0.04;  // smooth-min blend radius of the implicit surface

  // The implicit function of pose `pose` at x: negative inside, zero on the (exact, unmeshed) surface,
  // positive outside; within blend_radius/4 of the signed distance to the union of the capsules.
  // Throws InvalidInput when `pose` is out of range.
  double signed_distance(int pose, const Eigen::Vector3d& x) const;
};

// Builds the figure. Throws InvalidInput on invalid options, SolverFailure when a pose cannot be meshed as a
// closed genus-0 manifold even on the refined grids (not observed in the valid option ranges). Progress
// ("synth", fraction of poses done) and one info line per pose go to the reporter.
SyntheticFigure synthetic_figure(const SyntheticFigureOptions& options = {},
                                 const Reporter& reporter = silent_reporter());

// Writes pose_00.obj, pose_01.obj, ... (coordinates with 17 significant digits) and skeleton_truth.json into
// `directory` (created if missing). The JSON is
//   {"format": "hskel-synthetic-truth", "version": 1,
//    "joints": [{"name", "parent" (joint index, -1 for the root), "parent_name" ("" for the root),
//                "positions": [[x, y, z] per pose]}],
//    "tips":   [{"name", "joint" (index of the joint its bone starts from), "positions": [...],
//                "ends": [...] (the end of its last bone per pose)}],
//    "poses":  [{"file": "pose_00.obj", "source_vertex": N, "vertices": V, "faces": F, "cell_size": h}]}
// Throws IoError when the directory cannot be created or a file cannot be written.
void write_synthetic_figure(const std::string& directory, const SyntheticFigure& figure);

}  // namespace hskel
