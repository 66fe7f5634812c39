#include "place_at_kinks.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "chain_paths.h"
#include "hskel/core/error.h"

namespace hskel {

double line_residual(const std::vector<std::vector<Eigen::Vector3d>>& paths, int from, int to) {
  double r = 0.0;
  for (const auto& path : paths) {
    // The residual is the scatter off the principal axis: the two smaller eigenvalues.
    const Eigen::Vector3d ev =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(detail::scatter(path, from, to), Eigen::EigenvaluesOnly)
            .eigenvalues();
    r += ev(0) + ev(1);
  }
  return r;
}

std::vector<int> place_at_kinks(const std::vector<int>& maxima, const std::vector<double>& s,
                                const std::vector<bool>& allowed, double reach, double chain_reach,
                                const std::vector<std::vector<Eigen::Vector3d>>& paths) {
  const int S = static_cast<int>(s.size());
  if (static_cast<int>(allowed.size()) != S) throw InvalidInput("place_at_kinks: s and allowed differ in size");
  detail::check_chain("place_at_kinks", "maxima", maxima, paths, S, 1);
  const int m = static_cast<int>(maxima.size());
  if (m == 0) return {};
  const double r = m >= 2 ? chain_reach : reach;
  // Each joint's candidate positions, its maximum first: ties keep the maxima where they are (a straight branch
  // has no bend to move to). A maximum with no admissible position stays.
  std::vector<std::vector<int>> cand(m);
  for (int j = 0; j < m; ++j) {
    auto admissible = [&](int t) { return t >= 3 && t <= S - 4 && allowed[t] && std::abs(s[t] - s[maxima[j]]) <= r; };
    cand[j].push_back(maxima[j]);
    for (int t = 3; t <= S - 4; ++t)
      if (t != maxima[j] && admissible(t)) cand[j].push_back(t);
    if (!admissible(maxima[j]) && cand[j].size() > 1) cand[j].erase(cand[j].begin());
  }
  // Dynamic programming over the joints in order: cost[j][a] is the least residual of the stretches from the
  // branch's start to joint j at cand[j][a]; each stretch keeps at least 4 positions. Written by hand: a shortest
  // path over a few hundred candidates, no library needed.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> cost(m);
  std::vector<std::vector<int>> from(m);
  for (int j = 0; j < m; ++j) {
    cost[j].assign(cand[j].size(), inf);
    from[j].assign(cand[j].size(), -1);
    for (size_t a = 0; a < cand[j].size(); ++a) {
      const int t = cand[j][a];
      if (j == 0) {
        if (t >= 3) cost[0][a] = line_residual(paths, 0, t);
        continue;
      }
      for (size_t b = 0; b < cand[j - 1].size(); ++b) {
        const int u = cand[j - 1][b];
        if (t < u + 3 || cost[j - 1][b] == inf) continue;
        const double c = cost[j - 1][b] + line_residual(paths, u, t);
        if (c < cost[j][a]) cost[j][a] = c, from[j][a] = static_cast<int>(b);
      }
    }
  }
  double best = inf;
  int at = -1;
  for (size_t a = 0; a < cand[m - 1].size(); ++a) {
    const int t = cand[m - 1][a];
    if (t > S - 4 || cost[m - 1][a] == inf) continue;
    const double c = cost[m - 1][a] + line_residual(paths, t, S - 1);
    if (c < best) best = c, at = static_cast<int>(a);
  }
  if (at < 0) return maxima;  // no admissible split (a branch too short for its joints' stretches)
  std::vector<int> out(m);
  for (int j = m - 1; j >= 0; --j) out[j] = cand[j][at], at = from[j][at];
  return out;
}

}  // namespace hskel
