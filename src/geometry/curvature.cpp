#include "hskel/geometry/curvature.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "hskel/geometry/cotan_laplacian.h"
#include "hskel/geometry/mass_matrix.h"
#include "hskel/geometry/vertex_normals.h"

namespace hskel {

Eigen::VectorXd mean_curvature(const Mesh& mesh, const Eigen::SparseMatrix<double>& L_in,
                               const Eigen::VectorXd& area_in) {
  const Eigen::SparseMatrix<double> L = L_in.rows() == mesh.num_vertices() ? L_in : cotan_laplacian(mesh);
  const Eigen::VectorXd area = area_in.size() == mesh.num_vertices() ? area_in : vertex_areas(mesh);
  const Eigen::MatrixX3d LX = L * mesh.V();
  const Eigen::MatrixX3d N = vertex_normals(mesh);
  Eigen::VectorXd H(mesh.num_vertices());
  for (int i = 0; i < H.size(); ++i)
    H[i] = area[i] > 0.0 ? 0.5 * LX.row(i).dot(N.row(i)) / area[i] : 0.0;
  const auto& boundary = mesh.boundary_vertex();
  Eigen::VectorXd Hb = H;
  for (int i = 0; i < H.size(); ++i) {
    if (!boundary[i]) continue;
    double s = 0.0;
    int n = 0;
    for (int k = mesh.vv_offset()[i]; k < mesh.vv_offset()[i + 1]; ++k) {
      const int j = mesh.vv_index()[k];
      if (!boundary[j]) s += H[j], ++n;
    }
    Hb[i] = n > 0 ? s / n : 0.0;
  }
  return Hb;
}

Eigen::VectorXd angle_defect(const Mesh& mesh) {
  const auto& V = mesh.V();
  const auto& F = mesh.F();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k);
      const Eigen::Vector3d a = V.row(F(f, (k + 1) % 3)) - V.row(i);
      const Eigen::Vector3d b = V.row(F(f, (k + 2) % 3)) - V.row(i);
      // atan2 of |a x b| and a.b is accurate for tiny and near-flat angles, unlike acos.
      sum[i] += std::atan2(a.cross(b).norm(), a.dot(b));
    }
  Eigen::VectorXd defect(mesh.num_vertices());
  for (int i = 0; i < defect.size(); ++i) {
    const bool referenced = mesh.vf_offset()[i + 1] > mesh.vf_offset()[i];
    defect[i] = referenced ? (mesh.boundary_vertex()[i] ? M_PI : 2.0 * M_PI) - sum[i] : 0.0;
  }
  return defect;
}

Eigen::VectorXd gaussian_curvature(const Mesh& mesh, const Eigen::VectorXd& area_in) {
  const Eigen::VectorXd area = area_in.size() == mesh.num_vertices() ? area_in : vertex_areas(mesh);
  const Eigen::VectorXd defect = angle_defect(mesh);
  Eigen::VectorXd K(defect.size());
  for (int i = 0; i < K.size(); ++i) K[i] = area[i] > 0.0 ? defect[i] / area[i] : 0.0;
  return K;
}

}  // namespace hskel
