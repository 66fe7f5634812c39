// Polylines (isocurves, Reeb graphs, skeletons) as OBJ `v`/`l` records, which Blender, MeshLab and
// ParaView open as line sets.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace hskel {

struct Polyline {
  Eigen::MatrixX3d points;  // #P by 3
  bool closed = false;      // joins the last point to the first
};

// Writes every polyline as one `l` record. Throws IoError when the file cannot be written.
void write_polylines_obj(const std::string& path, const std::vector<Polyline>& polylines);

// Writes a graph: nodes (#N by 3) as vertices, each edge (a, b) as a two-point `l` record.
void write_graph_obj(const std::string& path, const Eigen::MatrixX3d& nodes,
                     const std::vector<std::pair<int, int>>& edges);

}  // namespace hskel
