#include "hskel/reeb/resample_isocurve.h"

#include <algorithm>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {

Eigen::MatrixX3d resample_isocurve(const Isocurve& curve, int n) {
  if (n < 1) throw InvalidInput("resample_isocurve: n must be >= 1");
  const Eigen::MatrixX3d& p = curve.points;
  const int P = static_cast<int>(p.rows());
  if (P == 0) return Eigen::MatrixX3d(0, 3);
  if (P == 1) return p.row(0).replicate(n, 1);
  const int S = curve.closed ? P : P - 1;  // segment i joins points i and i + 1 (mod P)
  // A loop starts at its point farthest from its centre (the first such point, in the loop's own order), not at
  // whichever point the level set's chaining happened to begin with: the samples are then the same however the mesh
  // numbers its vertices and faces.
  int first = 0;
  if (curve.closed)
    for (int i = 1; i < P; ++i)
      if ((p.row(i).transpose() - curve.center).squaredNorm() > (p.row(first).transpose() - curve.center).squaredNorm())
        first = i;
  auto point = [&](int i) { return p.row((first + i) % P); };
  std::vector<double> at(S + 1, 0.0);  // arc length at the start of each segment
  for (int i = 0; i < S; ++i) at[i + 1] = at[i] + (point(i + 1) - point(i)).norm();
  const double total = at[S];
  Eigen::MatrixX3d out(n, 3);
  for (int j = 0; j < n; ++j) {
    const double s = curve.closed ? (j + 0.5) * total / n : (n == 1 ? 0.5 : static_cast<double>(j) / (n - 1)) * total;
    const int i = std::clamp(static_cast<int>(std::upper_bound(at.begin(), at.end(), s) - at.begin()) - 1, 0, S - 1);
    const double len = at[i + 1] - at[i], u = len > 0.0 ? std::clamp((s - at[i]) / len, 0.0, 1.0) : 0.0;
    out.row(j) = (1.0 - u) * point(i) + u * point(i + 1);
  }
  return out;
}

}  // namespace hskel
