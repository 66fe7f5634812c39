// skeleton.json: the documented, versioned result of `hskel extract` (schema in docs/skeleton-json.md),
// and the inspection files beside it (Reeb graphs, isocurves, skeletons as OBJ line sets).
#pragma once

#include <string>
#include <vector>

#include "hskel/skeleton/extract_skeleton.h"

namespace hskel {

// Writes DIR/skeleton.json. pose_files: the input files in order; options: the options used.
// extra_timings: further stage timings to record (e.g. "read" seconds). Throws IoError.
void write_skeleton_json(const std::string& path, const ExtractResult& result,
                         const std::vector<std::string>& pose_files, const ExtractOptions& options,
                         const std::vector<std::pair<std::string, double>>& extra_timings = {});

// Writes, for every pose k, DIR/reeb_graph_KK.obj (nodes and arcs), DIR/isocurves_KK.obj (every isocurve)
// and DIR/skeleton_KK.obj (joints and bones). Throws IoError.
void write_skeleton_inspection(const std::string& directory, const ExtractResult& result);

}  // namespace hskel
