// skeleton.json: the documented, versioned result of `hskel extract` (schema in docs/skeleton-json.md, read
// back by read_skeleton.h), and the inspection files beside it (Reeb graphs, isocurves, skeletons as OBJ).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "hskel/skeleton/extract_skeleton.h"

namespace hskel {

// Writes DIR/skeleton.json. pose_files: the input files in order; options: the options used (every field,
// grouped as ExtractOptions is); extra_timings: further stage timings (e.g. "read" seconds). Throws IoError.
void write_skeleton_json(const std::string& path, const ExtractResult& result,
                         const std::vector<std::string>& pose_files, const ExtractOptions& options,
                         const std::vector<std::pair<std::string, double>>& extra_timings = {});

// A parent for every node of an undirected graph of `num_nodes` nodes: a breadth-first spanning tree of each
// connected component from its lowest-numbered node, which gets -1. Gives a graph skeleton (a peer's, whose
// edges have no direction) the parent array of skeleton.json. Throws InvalidInput for an edge out of range.
std::vector<int> spanning_tree_parents(int num_nodes, const std::vector<std::pair<int, int>>& edges);

// Writes a graph skeleton of one mesh as a skeleton.json of one pose, e.g. a peer's (the CGAL
// mean-curvature-flow skeleton): `nodes` #N by 3, joined by `edges`, become joints "node_I" whose parents are
// spanning_tree_parents(); `peer` names the method, `seconds` its time (timings.total). Throws InvalidInput
// for an edge out of range, IoError.
void write_graph_skeleton_json(const std::string& path, const std::string& mesh_file,
                               const Eigen::MatrixX3d& nodes, const std::vector<std::pair<int, int>>& edges,
                               const std::string& peer, double seconds);

// Writes, for every pose k, DIR/reeb_graph_KK.obj (nodes and arcs), DIR/isocurves_KK.obj (every isocurve)
// and DIR/skeleton_KK.obj (joints and bones). Throws IoError.
void write_skeleton_inspection(const std::string& directory, const ExtractResult& result);

}  // namespace hskel
