#include "rig_fixtures.h"

#include <cmath>

#include "hskel/mesh/icosphere.h"
#include "test_support.h"

namespace hskel::test {

Mesh closed_tube(double r, double length, int segments, int rings) {
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  for (int i = 0; i <= rings; ++i)
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * M_PI * s / segments;
      V.emplace_back(length * i / rings, r * std::cos(a), r * std::sin(a));
    }
  auto id = [&](int i, int s) { return i * segments + (s % segments); };
  for (int i = 0; i < rings; ++i)
    for (int s = 0; s < segments; ++s) {
      F.emplace_back(id(i, s), id(i + 1, s + 1), id(i + 1, s));
      F.emplace_back(id(i, s), id(i, s + 1), id(i + 1, s + 1));
    }
  const int c0 = static_cast<int>(V.size());
  V.emplace_back(0.0, 0.0, 0.0);
  const int c1 = static_cast<int>(V.size());
  V.emplace_back(length, 0.0, 0.0);
  for (int s = 0; s < segments; ++s) {
    F.emplace_back(c0, id(0, s + 1), id(0, s));
    F.emplace_back(c1, id(rings, s), id(rings, s + 1));
  }
  Eigen::MatrixX3d VM(V.size(), 3);
  Eigen::MatrixX3i FM(F.size(), 3);
  for (size_t i = 0; i < V.size(); ++i) VM.row(i) = V[i].transpose();
  for (size_t i = 0; i < F.size(); ++i) FM.row(i) = F[i].transpose();
  return Mesh(VM, FM);
}

Mesh with_shells(const Mesh& mesh, int shells, double shell_radius) {
  const Mesh sphere = icosphere(1, shell_radius);
  const Eigen::RowVector3d lo = mesh.V().colwise().minCoeff(), hi = mesh.V().colwise().maxCoeff();
  Eigen::MatrixX3d V(mesh.num_vertices() + shells * sphere.num_vertices(), 3);
  Eigen::MatrixX3i F(mesh.num_faces() + shells * sphere.num_faces(), 3);
  V.topRows(mesh.num_vertices()) = mesh.V();
  F.topRows(mesh.num_faces()) = mesh.F();
  unsigned state = 12345u;
  auto unit = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
  };
  for (int s = 0; s < shells; ++s) {
    const Eigen::RowVector3d c(lo.x() + unit() * (hi.x() - lo.x()), lo.y() + unit() * (hi.y() - lo.y()),
                               lo.z() + unit() * (hi.z() - lo.z()));
    const int v0 = mesh.num_vertices() + s * sphere.num_vertices(), f0 = mesh.num_faces() + s * sphere.num_faces();
    V.middleRows(v0, sphere.num_vertices()) = sphere.V().rowwise() + c;
    F.middleRows(f0, sphere.num_faces()) = sphere.F().array() + v0;
  }
  return Mesh(V, F);
}

Mesh scaled(const Mesh& mesh, double s) { return Mesh(mesh.V() * s, mesh.F()); }

const RiggedFigure& rigged_figure() {
  static const RiggedFigure f = [] {
    RiggedFigure r;
    const SyntheticFigure& fig = cached_synthetic_figure(4, 0.035, 3);
    for (const auto& p : fig.poses) r.mesh.push_back(p.mesh);
    for (const Mesh& m : r.mesh) r.poses.push_back(&m);
    ExtractOptions o;
    o.keep_geometry = true;
    r.skeleton = extract_skeleton(r.poses, fig.poses[0].source_vertex, o);
    r.rig = build_rig(r.poses, r.skeleton);
    return r;
  }();
  return f;
}

}  // namespace hskel::test
