#include "hskel/mesh/closest_point.h"

#include <algorithm>
#include <limits>
#include <nanoflann.hpp>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {

struct ClosestPointQuery::Impl {
  using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixX3d, 3>;
  explicit Impl(const Eigen::MatrixX3d& V) : tree(3, std::cref(V), 16) { tree.index->buildIndex(); }
  Tree tree;
};

ClosestPointQuery::ClosestPointQuery(const Mesh& mesh, int nearest_vertices)
    : impl_(std::make_unique<Impl>(mesh.V())), mesh_(&mesh), k_(std::max(1, nearest_vertices)) {}

ClosestPointQuery::~ClosestPointQuery() = default;

int ClosestPointQuery::nearest_vertex(const Eigen::Vector3d& p) const {
  Eigen::Index idx = 0;
  double d2 = 0.0;
  impl_->tree.query(p.data(), 1, &idx, &d2);
  return static_cast<int>(idx);
}

double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Ericson, Real-Time Collision Detection, 5.1.5.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0.0)) return {1, 0, 0};  // degenerate triangle
  const double v = vb / denom, w = vc / denom;
  return {1 - v - w, v, w};
}

SurfacePoint ClosestPointQuery::closest(const Eigen::Vector3d& p) const {
  const Mesh& m = *mesh_;
  const int k = std::min(k_, m.num_vertices());
  std::vector<Eigen::Index> idx(k);
  std::vector<double> d2(k);
  impl_->tree.query(p.data(), k, idx.data(), d2.data());
  SurfacePoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < k; ++i) {
    const int v = static_cast<int>(idx[i]);
    for (int j = m.vf_offset()[v]; j < m.vf_offset()[v + 1]; ++j) {
      const int f = m.vf_index()[j];
      const Eigen::Vector3d a = m.V().row(m.F()(f, 0)), b = m.V().row(m.F()(f, 1)), c = m.V().row(m.F()(f, 2));
      const Eigen::Vector3d bc = closest_point_on_triangle(p, a, b, c);
      const Eigen::Vector3d q = bc[0] * a + bc[1] * b + bc[2] * c;
      const double d = (q - p).norm();
      if (d < best.distance) {
        best.distance = d;
        best.face = f;
        best.barycentric = bc;
        best.position = q;
      }
    }
  }
  return best;
}

double ClosestPointQuery::interpolate(const Eigen::VectorXd& field, const SurfacePoint& s) const {
  if (field.size() != mesh_->num_vertices()) throw InvalidInput("interpolate: field size != vertex count");
  if (s.face < 0) throw InvalidInput("interpolate: invalid surface point");
  double v = 0.0;
  for (int k = 0; k < 3; ++k) v += s.barycentric[k] * field[mesh_->F()(s.face, k)];
  return v;
}

}  // namespace hskel
