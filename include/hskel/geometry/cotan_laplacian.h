// Cotangent Laplacian (SPEC "Notation"): L = -Delta, symmetric positive semi-definite, L * 1 = 0.
//   L(i,j) = -1/2 (cot alpha_ij + cot beta_ij) for an edge (i,j) with opposite angles alpha, beta;
//   L(i,i) = -sum_j L(i,j).
// Boundaries are natural (Neumann): a boundary edge has a single opposite angle. This is the "stiffness"
// (integrated) form; the pointwise Laplace-Beltrami operator is -M^-1 L with M from mass_matrix().
#pragma once

#include <Eigen/SparseCore>

#include "hskel/mesh/mesh.h"

namespace hskel {

// #V by #V sparse matrix. Precondition: none beyond a valid Mesh; degenerate faces contribute nothing
// (their cotangents are not finite and are skipped), so L stays finite.
Eigen::SparseMatrix<double> cotan_laplacian(const Mesh& mesh);

}  // namespace hskel
