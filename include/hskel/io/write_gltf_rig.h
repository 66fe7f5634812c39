// The rig as a rigged, animated glTF 2.0 binary (GLB), for Blender and other tools (issue 38; conventions in
// docs/exports.md). The file holds:
//   - the reference mesh in its own triangulation, with per-vertex normals (vertex_normals.h), as one
//   primitive;
//   - a skin: one node per joint, named after it, in the rig's hierarchy (rooted at rig.root), placed at the
//   joint's
//     reference position (the nodes' own translation / rotation are the reference pose), and inverse bind
//     matrices [I | -J_c^0];
//   - JOINTS_0 / WEIGHTS_0: the rig's weights (<= 4 per vertex, each row normalised in float); bone b's
//   weight goes
//     to the node of its child joint bone_joint[b], which carries that bone's rotation; the root carries none
//     and is the skin's first joint (unused slots: joint 0, weight 0), the others follow in index order;
//   - one animation, keyframe k = pose k at time k / frames_per_second, LINEAR: every joint node's rotation
//   and
//     translation (its frame in rig_export.h relative to its parent's), so that skinning by the file
//     reproduces the rig's linear blend skinning in every pose.
// Positions are in the meshes' own units and axes (glTF calls +Y up; the data are not turned).
#pragma once

#include <string>

#include "hskel/mesh/mesh.h"
#include "hskel/rig/rig.h"

namespace hskel {

struct GltfRigOptions {
  double frames_per_second = 24.0;  // keyframe k at k / frames_per_second seconds
  bool heat_weights = false;        // write the bone-heat weights instead of the fitted ones
  std::string animation = "poses";  // the animation's name

  bool is_valid(std::string* why) const;
};

// reference: the mesh the rig's weights belong to (the rig's reference pose). Written atomically (a temporary
// file beside `path`, then renamed). Throws InvalidInput for invalid options or a rig that does not match the
// mesh, its poses or its hierarchy; IoError naming `path` when it cannot be written.
void write_gltf_rig(const std::string& path, const Rig& rig, const Mesh& reference,
                    const GltfRigOptions& options = {});

}  // namespace hskel
