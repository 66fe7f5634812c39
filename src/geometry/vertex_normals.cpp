#include "hskel/geometry/vertex_normals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hskel {

Eigen::MatrixX3d face_normals(const Mesh& mesh) {
  const auto& V = mesh.V();
  const auto& F = mesh.F();
  Eigen::MatrixX3d N(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    N.row(f) = len > 0.0 ? Eigen::RowVector3d(n.transpose() / len) : Eigen::RowVector3d::Zero();
  }
  return N;
}

Eigen::MatrixX3d vertex_normals(const Mesh& mesh) {
  const auto& V = mesh.V();
  const auto& F = mesh.F();
  const Eigen::MatrixX3d FN = face_normals(mesh);
  Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(V.rows(), 3);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k);
      const Eigen::Vector3d a = (V.row(F(f, (k + 1) % 3)) - V.row(i)).normalized();
      const Eigen::Vector3d b = (V.row(F(f, (k + 2) % 3)) - V.row(i)).normalized();
      const double angle = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
      if (std::isfinite(angle)) N.row(i) += angle * FN.row(f);
    }
  for (int i = 0; i < N.rows(); ++i) {
    const double len = N.row(i).norm();
    if (len > 0.0) N.row(i) /= len;
  }
  return N;
}

}  // namespace hskel
