// Synthetic articulated figure with known joints, the unit-test workhorse (issue 2, item 6).
//
// The character is the zero level set of a smooth union (polynomial smooth-min) of capsules, one capsule
// per bone of a known skeleton: a spine, a neck and head, and 2-4 limbs with 2-3 bones each. A pose rotates
// the bones about their parent joints by known angles (forward kinematics from the rest skeleton), and
// every pose is meshed on its own (its own grid resolution and offset), so the poses have different vertex
// counts and triangulations, as the paper's remeshed inputs do. Ground-truth joint positions are exact.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

struct SyntheticFigureOptions {
  int num_limbs = 4;          // 2..4: legs first, then arms (4 = a four-legged animal-like figure)
  int bones_per_limb = 2;     // 2..3 bones per limb (so 1..2 interior joints per limb)
  int num_poses = 4;          // >= 1; pose 0 is the rest pose
  double max_bend_degrees = 50.0;  // largest joint rotation used in poses 1..N-1
  double cell_size = 0.03;    // meshing grid cell, in units of the figure height (~1); smaller = finer
  double cell_jitter = 0.25;  // each pose uses cell_size * (1 + jitter * u), u in [-1, 1] from the seed
  unsigned seed = 1;          // fixes pose angles and per-pose grids

  bool is_valid(std::string* why) const;
};

struct SyntheticPose {
  Mesh mesh;                  // closed, genus-0, manifold
  Eigen::MatrixX3d joints;    // #J by 3 joint positions in this pose (row j = joint j)
  Eigen::MatrixX3d tips;      // #T by 3 surface points at the extremities (head tip first, then limb tips)
  int source_vertex = -1;     // mesh vertex nearest the head tip (the "nose")
};

struct SyntheticFigure {
  std::vector<std::string> joint_names;  // e.g. "pelvis", "chest", "neck", "head", "leg0_knee", ...
  std::vector<int> parents;              // parent joint index per joint, -1 for the root
  std::vector<std::string> tip_names;    // "head_tip", "leg0_tip", ...
  std::vector<SyntheticPose> poses;
};

// Builds the figure. Throws InvalidInput on invalid options. Progress per pose goes to the reporter.
SyntheticFigure synthetic_figure(const SyntheticFigureOptions& options = {},
                                 const Reporter& reporter = silent_reporter());

// Writes pose_00.obj, pose_01.obj, ... and skeleton_truth.json (joint names, parents, per-pose joint and
// tip positions, source vertex per pose) into `directory` (created if missing). Throws IoError.
void write_synthetic_figure(const std::string& directory, const SyntheticFigure& figure);

}  // namespace hskel
