#include "hskel/geometry/mass_matrix.h"

#include <Eigen/Geometry>

namespace hskel {

Eigen::VectorXd face_areas(const Mesh& mesh) {
  const auto& V = mesh.V();
  const auto& F = mesh.F();
  Eigen::VectorXd A(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    A[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  return A;
}

Eigen::VectorXd vertex_areas(const Mesh& mesh) {
  // Mixed Voronoi areas (Meyer, Desbrun, Schroeder, Barr 2003): the Voronoi cell inside non-obtuse
  // triangles, area/2 at an obtuse corner and area/4 at the other two. They sum to the surface area
  // exactly like barycentric areas, but curvature densities divided by them converge pointwise on irregular
  // vertices (barycentric areas are off by ~15% at the valence-5 vertices of an icosphere).
  const auto& V = mesh.V();
  const auto& F = mesh.F();
  Eigen::VectorXd m = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d p[3] = {V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))};
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    if (!(area > 0.0)) continue;
    double dots[3];
    for (int k = 0; k < 3; ++k) dots[k] = (p[(k + 1) % 3] - p[k]).dot(p[(k + 2) % 3] - p[k]);
    const int obtuse = dots[0] < 0 ? 0 : dots[1] < 0 ? 1 : dots[2] < 0 ? 2 : -1;
    for (int k = 0; k < 3; ++k) {
      double a;
      if (obtuse < 0) {
        // 1/8 sum over the two edges at k of |e|^2 cot(opposite angle).
        const int j = (k + 1) % 3, l = (k + 2) % 3;
        const double cot_l = dots[l] / (2.0 * area), cot_j = dots[j] / (2.0 * area);
        a = 0.125 * ((p[j] - p[k]).squaredNorm() * cot_l + (p[l] - p[k]).squaredNorm() * cot_j);
      } else {
        a = k == obtuse ? 0.5 * area : 0.25 * area;
      }
      m[F(f, k)] += a;
    }
  }
  return m;
}

Eigen::SparseMatrix<double> mass_matrix(const Mesh& mesh) {
  const Eigen::VectorXd m = vertex_areas(mesh);
  Eigen::SparseMatrix<double> M(m.size(), m.size());
  M.reserve(Eigen::VectorXi::Ones(m.size()));
  for (int i = 0; i < m.size(); ++i) M.insert(i, i) = m[i];
  M.makeCompressed();
  return M;
}

}  // namespace hskel
