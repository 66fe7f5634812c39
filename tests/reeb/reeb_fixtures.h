// Shapes and fields with a known Reeb graph, shared by the reeb tests.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "hskel/mesh/mesh.h"
#include "test_support.h"

namespace hskel::test {

// The mesh with every vertex mapped by R (a rotation keeps the orientation).
inline Mesh transformed(const Mesh& m, const Eigen::Matrix3d& R,
                        const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  Eigen::MatrixX3d V = (m.V() * R.transpose()).rowwise() + shift.transpose();
  return Mesh(V, m.F());
}

// Height along a direction (normalised here).
inline Eigen::VectorXd height(const Mesh& m, Eigen::Vector3d d) {
  d.normalize();
  return m.V() * d;
}

// A generic direction close to +z, so that heights have no ties on symmetric test meshes.
inline Eigen::Vector3d near_z() { return Eigen::Vector3d(0.0131, 0.0217, 1.0).normalized(); }

// Torus of major radius 2, minor 0.5 standing in the xz plane (its hole seen along y) and tilted by a few
// degrees, so that f = z is a Morse function: minimum, saddle (bottom of the hole), saddle (top), maximum.
inline Mesh standing_torus(int major = 64, int minor = 24) {
  const Mesh flat = torus(2.0, 0.5, major, minor);
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return transformed(flat, R);
}

// A sphere with two horns pointing up-left and up-right (radial bumps at 45 degrees from +z in the xz plane):
// the height along z has one minimum, one saddle between the horns and two maxima at the horn tips, so its
// Reeb graph is a "Y".
inline Mesh two_horns(int subdivisions = 5) {
  const Mesh s = icosphere(subdivisions, 1.0);
  Eigen::MatrixX3d V = s.V();
  const Eigen::Vector3d d1(std::sin(M_PI / 4), 0.0, std::cos(M_PI / 4)),
      d2(-std::sin(M_PI / 4), 0.0, std::cos(M_PI / 4));
  for (int i = 0; i < V.rows(); ++i) {
    const Eigen::Vector3d p = V.row(i).transpose();
    const double g = std::exp(-(p - d1).squaredNorm() / 0.16) + std::exp(-(p - d2).squaredNorm() / 0.16);
    V.row(i) = (1.0 + 1.0 * g) * p.transpose();
  }
  return Mesh(V, s.F());
}

// The mesh with vertices relabelled by a random permutation: new vertex perm[i] is old vertex i. `f` is
// permuted alongside.
inline Mesh permuted(const Mesh& m, Eigen::VectorXd& f, unsigned seed) {
  const int n = m.num_vertices();
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  Eigen::MatrixX3d V(n, 3);
  Eigen::VectorXd g(n);
  for (int i = 0; i < n; ++i) {
    V.row(perm[i]) = m.V().row(i);
    g[perm[i]] = f[i];
  }
  Eigen::MatrixX3i F = m.F();
  for (int t = 0; t < F.rows(); ++t)
    for (int k = 0; k < 3; ++k) F(t, k) = perm[F(t, k)];
  f = g;
  return Mesh(V, F);
}

// Two meshes as one (b's vertices after a's).
inline Mesh merged(const Mesh& a, const Mesh& b) {
  Eigen::MatrixX3d V(a.num_vertices() + b.num_vertices(), 3);
  V << a.V(), b.V();
  Eigen::MatrixX3i F(a.num_faces() + b.num_faces(), 3);
  F << a.F(), (b.F().array() + a.num_vertices()).matrix();
  return Mesh(V, F);
}

}  // namespace hskel::test
