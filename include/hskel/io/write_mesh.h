// Writing meshes, per-vertex fields and point sets: OBJ and PLY (binary little-endian by default).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

#include "hskel/mesh/mesh.h"

namespace hskel {

struct WriteMeshOptions {
  // PLY only: binary little-endian (compact, exact) or ascii (readable).
  bool ply_binary = true;
};

// Writes `mesh` to `path`, format by extension (.obj or .ply). Per-vertex scalar fields, each of
// mesh.num_vertices() entries, are written as float64 vertex properties named by the map key (PLY only;
// for OBJ they are ignored). Throws IoError when the file cannot be written or the extension is not
// supported, InvalidInput when a field has the wrong size or a name is not a valid PLY identifier.
void write_mesh(const std::string& path, const Mesh& mesh,
                const std::map<std::string, Eigen::VectorXd>& vertex_fields = {},
                const WriteMeshOptions& options = {});

// Writes a point set (#P by 3) as a PLY of vertices only, with optional per-point scalar fields.
void write_points_ply(const std::string& path, const Eigen::MatrixX3d& points,
                      const std::map<std::string, Eigen::VectorXd>& point_fields = {},
                      const WriteMeshOptions& options = {});

}  // namespace hskel
