#include "hskel/skeleton/place_at_kinks.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "hskel/core/error.h"

namespace hskel {

double line_residual(const std::vector<std::vector<Eigen::Vector3d>>& paths, int from, int to) {
  double r = 0.0;
  for (const auto& path : paths) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int q = from; q <= to; ++q) mean += path[q];
    mean /= static_cast<double>(to - from + 1);
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int q = from; q <= to; ++q) C += (path[q] - mean) * (path[q] - mean).transpose();
    // The residual is the scatter off the principal axis: the two smaller eigenvalues.
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C, Eigen::EigenvaluesOnly).eigenvalues();
    r += ev(0) + ev(1);
  }
  return r;
}

std::vector<int> place_at_kinks(const std::vector<int>& maxima, const std::vector<double>& s,
                                const std::vector<bool>& allowed, double reach,
                                const std::vector<std::vector<Eigen::Vector3d>>& paths) {
  const int S = static_cast<int>(s.size());
  if (static_cast<int>(allowed.size()) != S) throw InvalidInput("place_at_kinks: s and allowed differ in size");
  for (const auto& path : paths)
    if (static_cast<int>(path.size()) != S) throw InvalidInput("place_at_kinks: a path has not one point per position");
  for (size_t j = 0; j < maxima.size(); ++j)
    if (maxima[j] < 0 || maxima[j] >= S || (j > 0 && maxima[j] <= maxima[j - 1]))
      throw InvalidInput("place_at_kinks: maxima must be increasing positions along the branch");
  std::vector<int> out = maxima;
  for (size_t j = 0; j < maxima.size(); ++j) {
    const int prev = j > 0 ? maxima[j - 1] : 0, next = j + 1 < maxima.size() ? maxima[j + 1] : S - 1;
    auto admissible = [&](int t) {
      return t >= prev + 3 && t <= next - 3 && allowed[t] && std::abs(s[t] - s[maxima[j]]) <= reach;
    };
    auto residual = [&](int t) { return line_residual(paths, prev, t) + line_residual(paths, t, next); };
    // Ties keep the maximum where it is (a straight branch has no bend to move to).
    double best = admissible(maxima[j]) ? residual(maxima[j]) : std::numeric_limits<double>::infinity();
    for (int t = prev + 3; t <= next - 3; ++t) {
      if (t == maxima[j] || !admissible(t)) continue;
      const double r = residual(t);
      if (r < best) best = r, out[j] = t;
    }
  }
  return out;
}

}  // namespace hskel
