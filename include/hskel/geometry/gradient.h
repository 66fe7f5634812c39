// Per-face gradient of a piecewise-linear per-vertex function:
//   grad u = 1 / (2 A) sum_i u_i (N x e_i),  e_i the edge opposite corner i (counter-clockwise), N the unit
// normal and A the area of the face. Degenerate faces get a zero gradient.
#pragma once

#include <Eigen/Core>

#include "hskel/mesh/mesh.h"

namespace hskel {

// #F by 3 gradients of u (#V values).
Eigen::MatrixX3d face_gradient(const Mesh& mesh, const Eigen::VectorXd& u);

}  // namespace hskel
