#include "limb_sections.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hskel/core/error.h"

namespace hskel {

std::vector<Isocurve> limb_sections(const Mesh& mesh, const Eigen::VectorXd& tip_distance, double step, int count,
                                    const Eigen::VectorXd& H, const Eigen::VectorXd& K) {
  if (!(step > 0.0)) throw InvalidInput("limb_sections: step must be > 0");
  if (count < 0) throw InvalidInput("limb_sections: count must be >= 0");
  if (tip_distance.size() != mesh.num_vertices())
    throw InvalidInput("limb_sections: tip_distance has " + std::to_string(tip_distance.size()) +
                       " values for " + std::to_string(mesh.num_vertices()) + " vertices");
  std::vector<double> values(count);
  for (int j = 0; j < count; ++j) values[j] = (j + 1) * step;
  // level_sets needs finite values or NaN; an infinite distance (unreachable vertex) is absent.
  Eigen::VectorXd d = tip_distance;
  for (Eigen::Index i = 0; i < d.size(); ++i)
    if (std::isinf(d[i])) d[i] = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<Isocurve>> levels = level_sets(mesh, d, values, H, K);

  std::vector<Isocurve> out(count);
  Eigen::Index tip = -1;  // the vertex nearest the tip: the smallest finite distance
  for (Eigen::Index i = 0; i < d.size(); ++i)
    if (std::isfinite(d[i]) && (tip < 0 || d[i] < d[tip])) tip = i;
  if (tip < 0) return out;
  Eigen::Vector3d previous = mesh.V().row(tip).transpose();
  for (int j = 0; j < count; ++j) {
    std::vector<Isocurve>& curves = levels[j];
    if (curves.empty()) break;  // past the far end: this and every further section stay empty
    size_t best = 0;
    for (size_t c = 1; c < curves.size(); ++c)
      if ((curves[c].center - previous).squaredNorm() < (curves[best].center - previous).squaredNorm()) best = c;
    out[j] = std::move(curves[best]);
    previous = out[j].center;
  }
  return out;
}

int cap_section(const std::vector<Isocurve>& sections, double step) {
  const int n = static_cast<int>(sections.size());
  int best = n;
  double best_ratio = 0.9;  // a rim within 10% of a hemisphere's, else none
  for (int j = 0; j < n; ++j) {
    if (!(sections[j].length > 0.0)) break;
    const double ratio = (j + 1) * step / (0.25 * sections[j].length);
    if (ratio >= 1.0) return j;
    // Only a peak counts as the rim of a flat cap: the ratio falling again after it.
    if (ratio > best_ratio) best_ratio = ratio, best = j;
  }
  if (best < n && best + 1 < n && sections[best + 1].length > 0.0) return best;
  return n;
}

std::vector<int> limb_section_ends(const std::vector<std::vector<double>>& lengths, const std::vector<int>& start,
                                   double growth) {
  if (lengths.size() != start.size())
    throw InvalidInput("limb_section_ends: " + std::to_string(lengths.size()) + " poses of sections and " +
                       std::to_string(start.size()) + " starts");
  if (!(growth >= 0.0)) throw InvalidInput("limb_section_ends: growth must be >= 0");
  const size_t n = lengths.size();
  std::vector<int> present(n, 0), first(n, 0);  // non-empty sections; where the growth test starts
  for (size_t k = 0; k < n; ++k) {
    const auto& len = lengths[k];
    while (present[k] < static_cast<int>(len.size()) && len[present[k]] > 0.0) ++present[k];
    first[k] = std::clamp(start[k], 0, present[k]);
  }
  auto radius = [&](size_t k, int j) {  // mean over +-2 sections
    double sum = 0.0;
    int count = 0;
    for (int i = std::max(0, j - 2); i <= std::min(present[k] - 1, j + 2); ++i) sum += lengths[k][i], ++count;
    return count > 0 ? sum / count / (2.0 * M_PI) : 0.0;
  };
  std::vector<int> ends(n, 0);
  if (n == 0) return ends;
  std::vector<double> at_saddle(n);
  for (size_t k = 0; k < n; ++k) at_saddle[k] = radius(k, first[k] - 1);
  std::nth_element(at_saddle.begin(), at_saddle.begin() + n / 2, at_saddle.end());
  const double limit = (1.0 + growth) * at_saddle[n / 2];
  for (size_t k = 0; k < n; ++k) {
    int end = first[k];
    while (end < present[k] && radius(k, end) <= limit) ++end;
    ends[k] = end;
  }
  return ends;
}

CurveFieldStats field_on_curve(const Mesh& mesh, const Eigen::VectorXd& field, const Isocurve& curve) {
  CurveFieldStats s;
  if (curve.edges.empty()) return s;
  s.max = -std::numeric_limits<double>::infinity();
  for (size_t p = 0; p < curve.edges.size(); ++p) {
    const int e = curve.edges[p];
    const double v = (1.0 - curve.t[p]) * field[mesh.E()(e, 0)] + curve.t[p] * field[mesh.E()(e, 1)];
    s.mean += v / static_cast<double>(curve.edges.size());
    s.max = std::max(s.max, v);
  }
  return s;
}

}  // namespace hskel
