// The rig's skeleton and poses as BVH (Biovision hierarchy; issue 38, conventions in docs/exports.md), as
// Blender's importer (io_anim_bvh/import_bvh.py) reads it:
//   HIERARCHY: ROOT at rig.root, a JOINT per other joint (depth first, children in index order), named by
//     token_names (rig_export.h); OFFSET = the joint's reference position relative to its parent's (the
//     root's: its reference position); CHANNELS: the root's 6 (Xposition Yposition Zposition Zrotation
//     Xrotation Yrotation), every other joint's 3 (Zrotation Xrotation Yrotation); an End Site beyond every
//     tip, along its bone.
//   MOTION: one frame per pose, Frame Time 1 / frames_per_second; the root's position is absolute (Blender
//     subtracts the root's OFFSET); a joint's rotation is relative to its parent's, R = Rz Rx Ry, in degrees.
// A BVH joint's rotation turns all its children's fixed offsets, so a junction cannot give each of its bones
// a rotation of its own as the rig does: a joint with one child takes the rotation of that child's bone; a
// junction the rotation that best turns its outgoing rest bone vectors onto the pose's (Kabsch), pulled
// slightly towards its bones' own rotations so that collinear bones still have a twist; a tip the rotation of
// the bone that ends at it. Below a junction the joints therefore land near, not at, the rig's
// (bvh_joint_deviation).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/rig/rig.h"

namespace hskel {

struct BvhOptions {
  double frames_per_second = 24.0;       // Frame Time = 1 / frames_per_second
  double end_site = 0.25;                // a tip's End Site: this fraction of its bone, beyond the tip
  double junction_rotation_pull = 1e-3;  // weight of a junction's bones' rotations against its bone vectors

  bool is_valid(std::string* why) const;
};

// What a BVH of the rig encodes, per pose: every joint's rotation from the reference (world axes) and where
// BVH's fixed offsets turned by them put every joint.
struct BvhMotion {
  std::vector<std::vector<Eigen::Matrix3d>> rotation;  // [pose][joint]
  std::vector<Eigen::MatrixX3d> joints;                // [pose], #J by 3
};

// Throws InvalidInput for invalid options or a rig that cannot be exported (check_exportable_rig).
BvhMotion bvh_motion(const Rig& rig, const BvhOptions& options = {});

// Per pose, the largest distance between a BVH joint and the rig's joint, over `diagonal`.
std::vector<double> bvh_joint_deviation(const Rig& rig, const BvhMotion& motion, double diagonal);

// Angles (degrees) z, x, y with R = Rz(z) Rx(x) Ry(y), x in [-90, 90].
Eigen::Vector3d euler_zxy_degrees(const Eigen::Matrix3d& R);

// Written atomically. Throws InvalidInput as bvh_motion, IoError naming `path` when it cannot be written.
void write_bvh(const std::string& path, const Rig& rig, const BvhOptions& options = {});

}  // namespace hskel
