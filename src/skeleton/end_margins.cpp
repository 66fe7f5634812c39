#include "end_margins.h"

#include <algorithm>
#include <cmath>

#include "hskel/core/error.h"

namespace hskel {

double end_margin_weight(double from_end, double margin, double taper) {
  if (!(taper > 0.0)) return from_end >= margin ? 1.0 : 0.0;
  const double x = std::clamp((from_end - (margin - taper)) / (2.0 * taper), 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

std::vector<double> end_margins(const std::vector<double>& s, const std::vector<double>& radius, double margin,
                                double taper, double pointed_tip_ratio) {
  if (s.size() != radius.size()) throw InvalidInput("end_margins: arc length and radius differ in size");
  if (!(margin >= 0.0) || !(taper >= 0.0 && taper <= margin) || !(pointed_tip_ratio >= 0.0))
    throw InvalidInput("end_margins: needs margin >= 0, 0 <= taper <= margin and pointed_tip_ratio >= 0");
  for (double r : radius)
    if (!(r >= 0.0)) throw InvalidInput("end_margins: a radius is negative or not a number");
  const int T = static_cast<int>(s.size());
  std::vector<double> out(T, 0.0);
  if (T == 0) return out;
  // The tip's unit: the median radius on a pointed tip, else 0 (the local radius alone).
  double tip_unit = 0.0;
  if (pointed_tip_ratio > 0.0) {
    std::vector<double> sorted = radius;
    std::nth_element(sorted.begin(), sorted.begin() + T / 2, sorted.end());
    const double median = sorted[T / 2];
    if (radius[T - 1] < pointed_tip_ratio * median) tip_unit = median;
  }
  for (int t = 0; t < T; ++t) {
    const double r = std::max(radius[t], 1e-300);
    const double from_start = (s[t] - s[0]) / r, from_tip = (s[T - 1] - s[t]) / std::max(r, tip_unit);
    out[t] = end_margin_weight(std::min(from_start, from_tip), margin, taper);
  }
  return out;
}

}  // namespace hskel
