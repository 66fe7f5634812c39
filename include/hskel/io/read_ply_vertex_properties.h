// Reading the per-vertex scalar properties of a PLY file (ascii or binary), e.g. the fields written by
// write_mesh() / write_points_ply().
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

namespace hskel {

// Every scalar property of the `vertex` element by name (x, y, z included), each with one value per vertex
// in file order. The indices match read_mesh() of the same file only when its clean-up removed no vertex.
// Throws IoError (naming the file) when the file is missing or not a valid PLY file.
std::map<std::string, Eigen::VectorXd> read_ply_vertex_properties(const std::string& path);

}  // namespace hskel
