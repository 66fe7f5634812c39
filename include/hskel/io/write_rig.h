// A rig on disk (schema in docs/rig-json.md): DIR/rig.json (skeleton with its root, bones with their per-pose
// transforms, the §4.2 pose parameters, file names), DIR/reference.obj (the reference mesh the weights belong to),
// DIR/weights_fitted.csv and DIR/weights_heat.csv (sparse: one "vertex,bone,weight" line per non-zero weight),
// DIR/correspondence_KK.csv (per pose: "vertex,face,b0,b1,b2"), and per pose DIR/reconstructed_KK.obj (the reference
// skinned into pose KK) with DIR/error_KK.ply (the reference mesh with per-vertex `error`: the distance from the
// skinned vertex to its corresponding point on the pose, over the pose's diagonal).
#pragma once

#include <string>
#include <vector>

#include "hskel/mesh/mesh.h"
#include "hskel/rig/rig.h"

namespace hskel {

// poses: the rig's poses (for their diagonals); files: their paths, recorded in rig.json. Throws IoError naming the
// file that cannot be written, InvalidInput when the sizes do not match the rig.
void write_rig(const std::string& directory, const Rig& rig, const std::vector<const Mesh*>& poses,
               const std::vector<std::string>& files);

// The rig's bone names: the bone ending at joint c is named after c.
std::string bone_name(const Rig& rig, int bone);

}  // namespace hskel
