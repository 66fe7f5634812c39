#include "hskel/geometry/cotan_laplacian.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace hskel {

Eigen::SparseMatrix<double> cotan_laplacian(const Mesh& mesh) {
  const auto& V = mesh.V();
  const auto& F = mesh.F();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(12 * static_cast<size_t>(F.rows()));
  for (int f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      // Angle at corner k is opposite the edge (k+1, k+2).
      const int i = F(f, k), j = F(f, (k + 1) % 3), l = F(f, (k + 2) % 3);
      const Eigen::Vector3d a = V.row(j) - V.row(i), b = V.row(l) - V.row(i);
      const double cross = a.cross(b).norm();
      if (!(cross > 0.0)) continue;  // degenerate face: no well-defined angle
      const double w = 0.5 * a.dot(b) / cross;
      t.emplace_back(j, l, -w);
      t.emplace_back(l, j, -w);
      t.emplace_back(j, j, w);
      t.emplace_back(l, l, w);
    }
  }
  Eigen::SparseMatrix<double> L(mesh.num_vertices(), mesh.num_vertices());
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

}  // namespace hskel
