// A rig read back from its directory (write_rig.h, docs/rig-json.md): the skeleton, the bones' per-pose transforms,
// the pose parameters, both sets of weights and the reference mesh. The correspondences are not read.
#pragma once

#include <string>
#include <vector>

#include "hskel/mesh/mesh.h"
#include "hskel/rig/rig.h"

namespace hskel {

struct RigFile {
  std::string directory;
  Rig rig;                          // correspondence empty
  Mesh reference;                   // DIR/reference.obj
  std::vector<std::string> poses;   // the pose files recorded
};

// Throws IoError naming the file and the field when a file is missing, not of its format, or its sizes disagree.
RigFile read_rig(const std::string& directory);

}  // namespace hskel
