#include "hskel/geometry/gradient.h"

#include <Eigen/Geometry>

#include "hskel/core/error.h"

namespace hskel {

Eigen::MatrixX3d face_gradient(const Mesh& mesh, const Eigen::VectorXd& u) {
  if (u.size() != mesh.num_vertices()) throw InvalidInput("face_gradient: one value per vertex expected");
  const auto& V = mesh.V();
  const auto& F = mesh.F();
  Eigen::MatrixX3d G(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
    const Eigen::Vector3d n2 = (p1 - p0).cross(p2 - p0);  // 2 A N
    const double dbl = n2.squaredNorm();
    if (!(dbl > 0.0)) {
      G.row(f).setZero();
      continue;
    }
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = V.row(F(f, (k + 2) % 3)) - V.row(F(f, (k + 1) % 3));
      g += u[F(f, k)] * n2.cross(e);
    }
    G.row(f) = (g / dbl).transpose();  // (2A N x e) / (2A)^2 = N x e / (2A)
  }
  return G;
}

}  // namespace hskel
