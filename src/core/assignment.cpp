#include "hskel/core/assignment.h"

#include <cmath>
#include <limits>

#include "hskel/core/error.h"

namespace hskel {

std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost_in) {
  const int n = static_cast<int>(cost_in.rows()), m = static_cast<int>(cost_in.cols());
  if (n == 0) return {};
  if (n > m) throw InvalidInput("min_cost_assignment: more rows than columns; transpose the cost matrix");
  if (cost_in.hasNaN()) throw InvalidInput("min_cost_assignment: the cost matrix has NaN entries");
  // Replace "forbidden" by a large finite cost so the potentials stay finite; such pairs are dropped below.
  double finite_max = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      if (std::isfinite(cost_in(i, j))) finite_max = std::max(finite_max, std::abs(cost_in(i, j)));
  const double big = 1e6 * (finite_max + 1.0) * (n + 1);
  Eigen::MatrixXd a = cost_in.unaryExpr([&](double c) { return std::isfinite(c) ? c : big; });

  // Shortest augmenting paths with potentials (e-maxx formulation, 1-based).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j])
          u[p[j]] += delta, v[j] -= delta;
        else
          minv[j] -= delta;
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= m; ++j)
    if (p[j] > 0 && std::isfinite(cost_in(p[j] - 1, j - 1))) row_to_col[p[j] - 1] = j - 1;
  return row_to_col;
}

}  // namespace hskel
