// Conformal factor of Ben-Chen & Gotsman ("Characterizing shape using conformal factors", 3DOR 2008), the
// baseline descriptor of paper §4.4 (SPEC "Shape signature").
//
// phi is the (linearised) log of the local scale that makes the Gaussian curvature constant: under the metric
// e^{2 phi} g the curvature is e^{-2 phi} (K - Delta phi), Delta the (negative semi-definite)
// Laplace-Beltrami operator, so a target curvature K_T needs Delta phi = K - K_T to first order. With this
// code base's cotan Laplacian L = -Delta, positive semi-definite, in its integrated (stiffness) form and the
// lumped mass M:
//     L phi = M (K_T - K),     K_T constant on each component with sum_v K_T A_v = 2 pi chi.
// Sign: phi is low where the surface must shrink to become round (the tips of protrusions, K > K_T nearby,
// where L phi < 0 makes phi locally subharmonic) and high on flat or saddle-shaped parts (K < K_T). M K is
// the angle defect (curvature.h), and the defects of a component sum to 2 pi chi exactly (the discrete
// Gauss-Bonnet theorem, boundary terms included), so K_T = (sum of the defects) / area of the component: it
// is 2 pi chi / area, and the right-hand side sums to zero to round-off even where a non-manifold mesh breaks
// the theorem, which keeps the singular system consistent. The system is solved with one vertex per component
// pinned and phi is then shifted to zero area-weighted mean on each component: phi is defined up to a
// constant, and this one does not depend on the pin, the scale or the triangulation. Every ingredient (L, M,
// the angle defects) is intrinsic, so phi does not change under isometric bending, and it does not change
// under scaling either (L is scale-free in 2-D, M K_T and the defects too).
#pragma once

#include <Eigen/Core>

#include "hskel/harmonic/harmonic_field.h"
#include "hskel/mesh/mesh.h"
#include "hskel/solver/cholesky_solver.h"

namespace hskel {

struct ConformalFactorOptions {
  CholeskySolverOptions solver;
};

// #V conformal factor, zero area-weighted mean on each connected component (0 on unreferenced vertices).
//   mesh  the surface (any number of components, boundaries allowed: natural boundary conditions)
//   ops   its operators (mesh_operators): L, vertex_area and elimination_order are used
//   factored  optional: ops.L already factored with the first vertex of each component and every unreferenced
//             vertex fixed, in that order (HeatGeodesicSolver::poisson_solver()), reused instead of factoring
//             L here
// Throws InvalidInput when ops do not belong to the mesh (sizes) or `factored` fixes other vertices,
// SolverFailure when the solve fails.
Eigen::VectorXd conformal_factor(const Mesh& mesh, const MeshOperators& ops,
                                 const ConformalFactorOptions& options = {},
                                 const CholeskySolver* factored = nullptr);

}  // namespace hskel
