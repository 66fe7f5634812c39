// The rig in RigNet's plain-text rig format (Xu et al. 2020, "RigNet: Neural Rigging for Articulated
// Characters"; the reader and writer are utils/rig_parser.py, Info.load / Info.save, of
// github.com/zhan-xu/RigNet), on the reference pose:
//   joints NAME X Y Z      one line per joint, its reference position
//   root NAME
//   skin V NAME W NAME W   one line per reference vertex (0-based), its non-zero weights
//   hier PARENT CHILD      one line per bone, breadth first from the root
// RigNet binds a bone's weight to the bone's first (parent) joint, and where a joint has several children it
// first splits it into one joint per child bone, NAME_dup_I at the same place, the child's parent
// (io_utils.py, assemble_skel_skin and add_duplicate_joints; RigNet also nudges the duplicates, which is left
// out here). This writer does the same, so that every bone keeps a weight of its own. Names are token_names
// (rig_export.h).
#pragma once

#include <string>

#include "hskel/rig/rig.h"

namespace hskel {

struct RigNetOptions {
  bool heat_weights = false;  // write the bone-heat weights instead of the fitted ones
};

// Written atomically. Throws InvalidInput for a rig that cannot be exported (check_exportable_rig; the
// weights are checked against their own row count), IoError naming `path` when it cannot be written.
void write_rignet_rig(const std::string& path, const Rig& rig, const RigNetOptions& options = {});

// The text written by write_rignet_rig.
std::string rignet_rig_text(const Rig& rig, const RigNetOptions& options = {});

}  // namespace hskel
