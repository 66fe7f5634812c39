// Per-vertex unit normals, angle-weighted average of the incident face normals (Thürmer & Wüthrich), which
// does not depend on how a flat region is triangulated. Faces are oriented counter-clockwise = outward.
#pragma once

#include <Eigen/Core>

#include "hskel/mesh/mesh.h"

namespace hskel {

// #F by 3 unit face normals (zero rows for degenerate faces).
Eigen::MatrixX3d face_normals(const Mesh& mesh);

// #V by 3 unit vertex normals (zero rows for unreferenced vertices).
Eigen::MatrixX3d vertex_normals(const Mesh& mesh);

}  // namespace hskel
