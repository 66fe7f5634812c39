// Geodesic distance by the heat method (Crane, Weischedel, Wardetzky 2013), used by SPEC stage 2 (clustering
// extremities, symmetric boundary values) and by source-point mapping.
//   1. u = (M + t L)^-1 delta_s      heat diffused for a short time t = (t_factor * h)^2, h the triangulation's
//                                    area-weighted mean edge length
//   2. X = -grad u / |grad u|        per face
//   3. L phi = -div X                the distance up to a constant, shifted so that phi(s) = 0.
// Both systems are factored once in HeatGeodesicSolver; each query is two back-substitutions.
// Several components: the Poisson system pins one vertex per component; vertices of a component without
// a source get +infinity.
// Steps 2 and 3 run on a triangulation given by edge lengths (each face laid out in the plane), so that they
// use the same triangles as L: the mesh's own, or its intrinsic Delaunay triangulation
// (hskel/geometry/intrinsic_delaunay.h), which keeps the distance accurate on meshes full of obtuse faces.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "hskel/geometry/intrinsic_delaunay.h"
#include "hskel/mesh/mesh.h"
#include "hskel/solver/cholesky_solver.h"

namespace hskel {

struct HeatGeodesicOptions {
  // Diffusion time t = (t_factor * h)^2, h the area-weighted mean edge length (area_weighted_edge_length); 1
  // is Crane et al.'s value [hskel]. Unlike the count-weighted mean, h is the spacing over most of a sculpted
  // mesh, so t is not too short away from its crowded details (measured: docs/tuning-log.md).
  double t_factor = 1.0;
  // Factor L for the Poisson step here [hskel]. false: the caller solves it with its own factorisation of L
  // (distance_with), which saves one factorisation per mesh.
  bool own_poisson_solver = true;
  CholeskySolverOptions solver;
};

class HeatGeodesicSolver {
 public:
  // triangulation: the mesh's faces with their lengths (extrinsic_triangulation) or its intrinsic Delaunay
  // triangulation; L: the cotan Laplacian of that triangulation; vertex_area: lumped mass (all reused, not
  // recomputed; the triangulation is copied); elimination_order: an elimination order of L's pattern for both
  // factorisations (MeshOperators::elimination_order), or null for their own. Throws InvalidInput when the
  // sizes do not match the mesh, SolverFailure when a factorisation fails.
  HeatGeodesicSolver(const Mesh& mesh, const IntrinsicTriangulation& triangulation,
                     const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& vertex_area,
                     const HeatGeodesicOptions& options = {}, const Eigen::VectorXi* elimination_order = nullptr);
  ~HeatGeodesicSolver();

  // #V distance to the nearest of `sources` (vertex indices). Throws InvalidInput for an empty or
  // out-of-range source list.
  Eigen::VectorXd distance(const std::vector<int>& sources) const;

  // As distance(), with the Poisson step solved by `poisson`, a factorisation of the same L whose fixed
  // vertices (held at 0) contain the sources: the result is the distance to that fixed set (e.g. the
  // Poisson field's source disc, reused instead of factoring L once more).
  Eigen::VectorXd distance_with(const CholeskySolver& poisson, const std::vector<int>& sources) const;

  // The Poisson step's factorisation: L with the first vertex of each connected component and every
  // unreferenced vertex fixed (in that order), for other solves of L that fix the same vertices (the conformal
  // factor); null when built with own_poisson_solver = false.
  const CholeskySolver* poisson_solver() const { return poisson_.get(); }

 private:
  const Mesh* mesh_;
  Eigen::VectorXd divergence(const std::vector<int>& sources) const;
  Eigen::VectorXd finish(Eigen::VectorXd phi, const std::vector<int>& sources) const;

  std::unique_ptr<CholeskySolver> heat_, poisson_;
  std::vector<int> pins_;               // one vertex per component for the Poisson solve
  Eigen::MatrixX3i F_;                  // the triangulation's faces
  // #F by 12, row-major (one face's coefficients together): per corner i, rot90(e_i) / (2 A) at 2i, 2i + 1, and
  // its divergence weight at 6 + 2i, 7 + 2i (the constructor says what they are).
  Eigen::Matrix<double, Eigen::Dynamic, 12, Eigen::RowMajor> face_;
};

// One-call form: builds the intrinsic Delaunay triangulation, its L, M and the solver; returns the distance
// from `source`.
Eigen::VectorXd heat_geodesic_distance(const Mesh& mesh, int source, const HeatGeodesicOptions& options = {});

}  // namespace hskel
