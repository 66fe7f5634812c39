// What the rig's exports (write_gltf_rig.h, write_bvh.h, write_rignet_rig.h) share: the hierarchy re-rooted
// at another joint, every joint's frame in every pose, and joint names that other tools can read as one
// token.
//
// A joint's frame: joint c (not the root) carries the rotation of the bone that ends at c, placed at c's
// position,
//   M_c^k = [R_b^k | T_b^k(J_c^0)],
// J_c^0 its position in the reference pose and T_b^k the bone's transform into pose k (T_b^k(J_c^0) is c's
// position in pose k: the transform takes the bone's joints there). The root's frame is [I | J_root^k]. With
// the inverse bind matrix [I | -J_c^0] of every joint, M_c^k [I | -J_c^0] = [R_b^k | T_b^k(J_c^0) - R_b^k
// J_c^0] = T_b^k: a joint hierarchy skins exactly as the rig's linear blend skinning does.
#pragma once

#include <string>
#include <vector>

#include "hskel/mesh/mesh.h"
#include "hskel/rig/rig.h"

namespace hskel {

// Throws InvalidInput naming what disagrees when the rig cannot be exported: no pose, a skeleton or
// transforms whose pose count differ, a parent array that is not one tree rooted at rig.root, bones that do
// not end one per non-root joint; with `reference`, weights (both sets) that are not one row per vertex over
// the rig's bones.
void check_exportable_rig(const Rig& rig, const Mesh* reference = nullptr);

// The rig with `root` as its hierarchy's root (reroot_skeleton.h). A bone is the segment between two joints,
// so its transforms and weights stay; only its child joint changes along the path from the old root to the
// new one, and the §4.2 pose parameters and breadth-first order are computed again. Throws InvalidInput when
// root is out of range or a bone does not join a joint to its parent.
Rig reroot_rig(const Rig& rig, int root);

// Per joint, its frame in pose `pose` (above). Throws InvalidInput when pose is out of range or the rig's
// bones do not match its skeleton.
std::vector<RigidTransform> joint_frames(const Rig& rig, int pose);

// Per joint, the bone that ends at it (-1 for the root). Throws InvalidInput as joint_frames.
std::vector<int> bone_of_joint(const Rig& rig);

// The joint names as tokens for whitespace-separated formats (BVH, RigNet): every run of characters other
// than letters, digits, '_', '-' and '.' becomes '_', an empty name becomes "joint", and a name met before
// gets "_<index>".
std::vector<std::string> token_names(const std::vector<std::string>& names);

}  // namespace hskel
