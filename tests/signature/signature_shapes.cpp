#include "signature/signature_shapes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "hskel/synth/marching_tetrahedra.h"

namespace hskel::test {
namespace {

// Signed distance to the axis-aligned box [lo, hi].
double box(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  const Eigen::Vector3d q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Signed distance to the solid cylinder of radius r about z, z in [z0, z1].
double cylinder(const Eigen::Vector3d& p, double r, double z0, double z1) {
  const double dr = std::hypot(p.x(), p.y()) - r;
  const double dz = std::max(z0 - p.z(), p.z() - z1);
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
}

ImplicitFunction shape_function(const std::string& name) {
  if (name == "cup")
    return [](const Eigen::Vector3d& p) {
      return std::max(cylinder(p, 0.35, 0.0, 1.0), -cylinder(p, 0.25, 0.1, 1.5)) - 0.02;
    };
  if (name == "vase")
    return [](const Eigen::Vector3d& p) {
      const double z = std::clamp(p.z(), 0.0, 1.0);
      const double r =
          0.12 + 0.18 * std::sin(M_PI * std::min(1.0, 1.3 * z)) + 0.08 * std::max(0.0, z - 0.85) / 0.15;
      // Not a distance, but a smooth implicit function with the right zero set and a gradient of about 1.
      return std::max(std::hypot(p.x(), p.y()) - r, std::max(-p.z(), p.z() - 1.0));
    };
  if (name == "chair")
    return [](const Eigen::Vector3d& p) {
      double d = box(p, {-0.4, -0.4, 0.42}, {0.4, 0.4, 0.54});        // seat
      d = std::min(d, box(p, {-0.4, 0.28, 0.54}, {0.4, 0.4, 1.15}));  // back
      for (double x : {-0.33, 0.33})
        for (double y : {-0.33, 0.33})
          d = std::min(d, box(p, {x - 0.06, y - 0.06, 0.0}, {x + 0.06, y + 0.06, 0.42}));
      return d - 0.015;
    };
  if (name == "torus")
    return [](const Eigen::Vector3d& p) {
      return std::hypot(std::hypot(p.x(), p.y()) - 0.4, p.z() - 0.5) - 0.15;
    };
  throw std::invalid_argument("implicit_shape: unknown shape '" + name + "'");
}

}  // namespace

std::vector<std::string> shape_names() { return {"cup", "vase", "chair", "torus"}; }

Mesh implicit_shape(const std::string& name, double cell, const Eigen::Vector3d& shift) {
  const ImplicitFunction phi = shape_function(name);
  const IsoGrid grid = iso_grid_around({-0.6, -0.6, -0.1}, {0.6, 0.6, 1.25}, cell, 2, shift);
  const IsoSurface s = marching_tetrahedra(phi, grid);
  return Mesh(s.V, s.F);
}

Mesh moved_and_relabelled(const Mesh& mesh, double degrees, const Eigen::Vector3d& axis, double scale,
                          std::vector<int>* permutation, unsigned seed) {
  std::mt19937 rng(seed);
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  std::vector<int> perm(nv);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  Eigen::MatrixX3d V(nv, 3);
  for (int v = 0; v < nv; ++v) V.row(perm[v]) = scale * (R * mesh.V().row(v).transpose()).transpose();
  std::vector<int> order(nf);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  Eigen::MatrixX3i F(nf, 3);
  for (int k = 0; k < nf; ++k) {
    const int f = order[k], r = k % 3;  // corners rotated, orientation kept
    for (int c = 0; c < 3; ++c) F(k, c) = perm[mesh.F()(f, (c + r) % 3)];
  }
  if (permutation) *permutation = perm;
  return Mesh(V, F);
}

}  // namespace hskel::test
