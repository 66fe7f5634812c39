#include "hskel/geometry/heat_geodesic.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hskel/core/error.h"
#include "hskel/geometry/mass_matrix.h"

namespace hskel {

HeatGeodesicSolver::HeatGeodesicSolver(const Mesh& mesh, const IntrinsicTriangulation& triangulation,
                                       const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& vertex_area,
                                       const HeatGeodesicOptions& options, const Eigen::VectorXi* elimination_order)
    : mesh_(&mesh) {
  if (L.rows() != mesh.num_vertices() || vertex_area.size() != mesh.num_vertices())
    throw InvalidInput("HeatGeodesicSolver: L and vertex_area must match the mesh's vertex count");
  if (triangulation.F.rows() != triangulation.l.rows() ||
      (triangulation.F.size() > 0 && (triangulation.F.minCoeff() < 0 || triangulation.F.maxCoeff() >= mesh.num_vertices())))
    throw InvalidInput("HeatGeodesicSolver: the triangulation does not match the mesh's vertices");
  if (!(options.t_factor > 0.0)) throw InvalidInput("HeatGeodesicOptions: t_factor must be positive");
  // The spacing over most of the surface (see HeatGeodesicOptions::t_factor); the mean edge if every face is degenerate.
  double spacing = area_weighted_edge_length(triangulation);
  if (!(spacing > 0.0)) spacing = mesh.mean_edge_length();
  const double h = options.t_factor * spacing;
  const double t = h * h;
  // The heat step uses the Laplacian with its positive off-diagonal entries (negative cotan weights of
  // obtuse angles) dropped and the diagonal adjusted, so that M + tL is an M-matrix: its inverse is
  // entrywise positive and the triangular solves keep the relative accuracy of the tiny values of u far from
  // the source (u decays like exp(-d / sqrt(t)), down to 1e-50 on a horse). With the plain cotan L those
  // values drown in round-off and the distance breaks down beyond a short radius. Only the direction of
  // grad u is used, so the perturbation barely changes the result; the Poisson step uses the exact L.
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd diag = vertex_area;
  for (int c = 0; c < L.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, c); it; ++it)
      if (it.row() != it.col() && it.value() < 0.0) {
        trip.emplace_back(it.row(), it.col(), t * it.value());
        diag[it.row()] -= t * it.value();
      }
  for (int i = 0; i < mesh.num_vertices(); ++i) trip.emplace_back(i, i, diag[i]);
  Eigen::SparseMatrix<double> A(mesh.num_vertices(), mesh.num_vertices());
  A.setFromTriplets(trip.begin(), trip.end());
  // Unreferenced vertices have a zero row in M + tL: fix them so the system stays definite.
  std::vector<int> unreferenced;
  for (int i = 0; i < mesh.num_vertices(); ++i)
    if (mesh.vertex_component()[i] < 0) unreferenced.push_back(i);
  // M + tL's pattern is L's with some off-diagonal entries dropped: L's elimination order serves it too.
  heat_ = std::make_unique<CholeskySolver>(A, unreferenced, options.solver, elimination_order);

  pins_.assign(mesh.num_components(), -1);
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    const int c = mesh.vertex_component()[i];
    if (c >= 0 && pins_[c] < 0) pins_[c] = i;
  }
  std::vector<int> fixed = pins_;
  fixed.insert(fixed.end(), unreferenced.begin(), unreferenced.end());
  if (options.own_poisson_solver)
    poisson_ = std::make_unique<CholeskySolver>(L, fixed, options.solver, elimination_order);

  // Per face, the two vectors of each corner that steps 2 and 3 need, laid out in the face's plane: the
  // corner's gradient basis vector rot90(e_i) (e_i the side opposite corner i, counter-clockwise) and its
  // divergence weight 1/2 (cot theta_{i+2} e1 + cot theta_{i+1} e2) (e1, e2 the sides from corner i).
  // Computed once; a query is then two dot products per corner (derived from the edge lengths at each query,
  // the divergence took about as long as a back-substitution; measured: docs/tuning-log.md).
  F_ = triangulation.F;
  const Eigen::MatrixX3d cot = half_cotangents(triangulation);
  face_.resize(F_.rows(), 12);
  for (int f = 0; f < F_.rows(); ++f) {
    const double l0 = triangulation.l(f, 0);
    const Eigen::Vector2d c2 = third_corner(l0, triangulation.l(f, 2), triangulation.l(f, 1));
    if (!(l0 * c2.y() > 0.0)) {  // degenerate: no gradient
      face_.row(f).setZero();
      continue;
    }
    const Eigen::Vector2d P[3] = {{0.0, 0.0}, {l0, 0.0}, c2};
    const double inv_area2 = 1.0 / (l0 * c2.y());  // grad u = 1 / (2 A) sum_i u_i rot90(e_i)
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d e = P[(i + 2) % 3] - P[(i + 1) % 3];
      face_(f, 2 * i) = -e.y() * inv_area2;
      face_(f, 2 * i + 1) = e.x() * inv_area2;
      const Eigen::Vector2d e1 = P[(i + 1) % 3] - P[i], e2 = P[(i + 2) % 3] - P[i];
      const Eigen::Vector2d w = cot(f, (i + 2) % 3) * e1 + cot(f, (i + 1) % 3) * e2;
      face_(f, 6 + 2 * i) = w.x();
      face_(f, 6 + 2 * i + 1) = w.y();
    }
  }
}

HeatGeodesicSolver::~HeatGeodesicSolver() = default;

Eigen::VectorXd HeatGeodesicSolver::divergence(const std::vector<int>& sources) const {
  const Mesh& mesh = *mesh_;
  const int n = mesh.num_vertices();
  if (sources.empty()) throw InvalidInput("heat geodesic: no source vertex given");
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  for (int s : sources) {
    if (s < 0 || s >= n)
      throw InvalidInput("heat geodesic: source vertex " + std::to_string(s) + " out of range [0, " +
                         std::to_string(n) + ")");
    delta[s] = 1.0;
  }
  const Eigen::VectorXd u = heat_->solve(delta);

  // Normalised gradient per face, in the face's own plane layout, and its integrated divergence per vertex.
  Eigen::VectorXd div = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < F_.rows(); ++f) {
    const double* c = face_.row(f).data();
    const int a = F_(f, 0), b = F_(f, 1), d = F_(f, 2);
    const double gx = u[a] * c[0] + u[b] * c[2] + u[d] * c[4];
    const double gy = u[a] * c[1] + u[b] * c[3] + u[d] * c[5];
    const double gn = std::sqrt(gx * gx + gy * gy);
    if (!(gn > 0.0)) continue;
    const double x = -gx / gn, y = -gy / gn;
    div[a] += c[6] * x + c[7] * y;
    div[b] += c[8] * x + c[9] * y;
    div[d] += c[10] * x + c[11] * y;
  }
  return div;
}

Eigen::VectorXd HeatGeodesicSolver::distance(const std::vector<int>& sources) const {
  if (!poisson_) throw InvalidInput("heat geodesic: built without its own Poisson solver; use distance_with");
  const Eigen::VectorXd div = divergence(sources);
  return finish(poisson_->solve(-div), sources);
}

Eigen::VectorXd HeatGeodesicSolver::distance_with(const CholeskySolver& poisson, const std::vector<int>& sources) const {
  if (poisson.size() != mesh_->num_vertices()) throw InvalidInput("distance_with: the solver's size is not the mesh's");
  const Eigen::VectorXd div = divergence(sources);
  return finish(poisson.solve(-div), sources);
}

Eigen::VectorXd HeatGeodesicSolver::finish(Eigen::VectorXd phi, const std::vector<int>& sources) const {
  const Mesh& mesh = *mesh_;
  const int n = mesh.num_vertices();
  // Shift each component so that its nearest source is at 0; source-less components are unreachable.
  const int nc = mesh.num_components();
  std::vector<double> offset(nc, std::numeric_limits<double>::infinity());
  for (int s : sources) {
    const int c = mesh.vertex_component()[s];
    if (c >= 0) offset[c] = std::min(offset[c], phi[s]);
  }
  for (int i = 0; i < n; ++i) {
    const int c = mesh.vertex_component()[i];
    if (c < 0 || !std::isfinite(offset[c]))
      phi[i] = std::numeric_limits<double>::infinity();
    else
      phi[i] = std::max(0.0, phi[i] - offset[c]);
  }
  return phi;
}

Eigen::VectorXd heat_geodesic_distance(const Mesh& mesh, int source, const HeatGeodesicOptions& options) {
  const IntrinsicTriangulation T = intrinsic_delaunay(mesh);
  const Eigen::SparseMatrix<double> L = cotan_laplacian(T, mesh.num_vertices());
  const Eigen::VectorXd area = vertex_areas(mesh);
  return HeatGeodesicSolver(mesh, T, L, area, options).distance({source});
}

}  // namespace hskel
