// Writing meshes, per-vertex fields and point sets: OBJ and PLY (binary little-endian by default).
// Coordinates and fields are written as float64 (binary) or with 17 significant digits (ascii, OBJ), so
// read_mesh() / read_ply_vertex_properties() give back exactly the values written.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

#include "hskel/mesh/mesh.h"

namespace hskel {

// Per-vertex colours, 8 bits per channel.
using VertexColors = Eigen::Matrix<unsigned char, Eigen::Dynamic, 3>;

struct WriteMeshOptions {
  // PLY only: binary little-endian (compact, exact) or ascii (readable).
  bool ply_binary = true;
  // PLY only: empty, or one colour per vertex (properties red, green, blue, after the fields).
  VertexColors vertex_colors;
};

// Writes `mesh` to `path`, format by extension (.obj or .ply). Per-vertex scalar fields, each of
// mesh.num_vertices() entries, are written as float64 vertex properties named by the map key (PLY only;
// for OBJ they are ignored), after x, y, z and in the map's order. Throws IoError when the file cannot be
// written or the extension is not supported, InvalidInput when a field has the wrong size or a name is not
// a valid PLY identifier (letters, digits and '_', not starting with a digit, not x/y/z).
void write_mesh(const std::string& path, const Mesh& mesh,
                const std::map<std::string, Eigen::VectorXd>& vertex_fields = {},
                const WriteMeshOptions& options = {});

// Writes a point set (#P by 3) as a PLY of vertices only, with optional per-point scalar fields (same rules
// as write_mesh). Throws IoError when the extension is not .ply or the file cannot be written.
void write_points_ply(const std::string& path, const Eigen::MatrixX3d& points,
                      const std::map<std::string, Eigen::VectorXd>& point_fields = {},
                      const WriteMeshOptions& options = {});

}  // namespace hskel
