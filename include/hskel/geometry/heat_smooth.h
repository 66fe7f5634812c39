// Smoothing a per-vertex field at a fixed physical scale: one implicit step of the heat equation,
//   (M + t L) x = M f,
// with L a positive semi-definite cotan Laplacian and M the lumped mass. It damps the field's components of
// wavelength below about sqrt(t) and keeps its integral (L's rows sum to zero), whatever the triangulation: a
// quantity computed per vertex (the discrete mean curvature) carries noise of the mesh's own scale, which then no
// longer depends on how finely or irregularly the surface is meshed.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace hskel {

// x with (diag(mass) + time L) x = diag(mass) field; time 0 returns the field. order: an elimination order of L's
// pattern (elimination_order in hskel/solver/cholesky_solver.h) or null. Throws InvalidInput for mismatched sizes, a
// negative or non-finite time, or a negative or all-zero mass; SolverFailure if the factorisation fails.
Eigen::VectorXd heat_smooth(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& mass,
                            const Eigen::VectorXd& field, double time, const Eigen::VectorXi* order = nullptr);

}  // namespace hskel
