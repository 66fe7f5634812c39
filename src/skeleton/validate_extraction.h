// Stage 0 of the extraction: its inputs checked before any work (extract_skeleton.h states the
// preconditions).
#pragma once

#include <vector>

#include "hskel/mesh/mesh.h"
#include "hskel/skeleton/extract_options.h"

namespace hskel {

// Throws InvalidInput, with a message naming the option, the pose or the vertex at fault, for invalid
// options, fewer than 2 poses, a null pose, a reference or a source vertex out of range, or pose_sources of
// the wrong size or out of range. Returns the reference's source: `source_vertex`, or the reference's entry
// of pose_sources when that is given (-1: choose one automatically).
int validate_extraction(const std::vector<const Mesh*>& poses, int source_vertex,
                        const ExtractOptions& options);

}  // namespace hskel
