#include "hskel/geometry/heat_smooth.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hskel/core/error.h"
#include "hskel/solver/cholesky_solver.h"

namespace hskel {

Eigen::VectorXd heat_smooth(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& mass,
                            const Eigen::VectorXd& field, double time, const Eigen::VectorXi* order) {
  const Eigen::Index n = L.rows();
  if (L.cols() != n || mass.size() != n || field.size() != n)
    throw InvalidInput("heat_smooth: L is " + std::to_string(L.rows()) + " by " + std::to_string(L.cols()) + ", mass has " +
                       std::to_string(mass.size()) + " entries and the field " + std::to_string(field.size()));
  if (!(std::isfinite(time) && time >= 0.0)) throw InvalidInput("heat_smooth: the time must be finite and >= 0");
  if (n == 0) return field;
  if (!(mass.minCoeff() >= 0.0) || !(mass.sum() > 0.0))
    throw InvalidInput("heat_smooth: the mass must be >= 0 and not all zero");
  if (time == 0.0) return field;
  // A vertex of zero mass (unreferenced) gets a tiny one, so that the system stays definite; its value is then 0
  // or its neighbours' mean.
  const double floor = 1e-12 * mass.sum() / static_cast<double>(n);
  Eigen::SparseMatrix<double> A = time * L;
  for (Eigen::Index i = 0; i < n; ++i) A.coeffRef(i, i) += std::max(mass[i], floor);
  const CholeskySolver solver(A, {}, {}, order);
  return solver.solve(Eigen::VectorXd(mass.cwiseProduct(field)));
}

}  // namespace hskel
