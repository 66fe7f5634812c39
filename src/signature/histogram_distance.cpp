#include "hskel/signature/histogram_distance.h"

#include <cmath>

#include "hskel/core/error.h"

namespace hskel {

const char* to_string(HistogramDistance d) {
  switch (d) {
    case HistogramDistance::l1:
      return "l1";
    case HistogramDistance::l2:
      return "l2";
    case HistogramDistance::chi_squared:
      return "chi2";
    case HistogramDistance::emd:
      return "emd";
  }
  return "?";
}

HistogramDistance histogram_distance_from_string(const std::string& name) {
  for (HistogramDistance d : all_histogram_distances())
    if (name == to_string(d)) return d;
  throw InvalidInput("unknown histogram distance '" + name + "' (known: l1, l2, chi2, emd)");
}

std::vector<HistogramDistance> all_histogram_distances() {
  return {HistogramDistance::l1, HistogramDistance::l2, HistogramDistance::chi_squared,
          HistogramDistance::emd};
}

double histogram_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b, HistogramDistance distance) {
  if (a.size() != b.size())
    throw InvalidInput("histogram_distance: histograms of " + std::to_string(a.size()) + " and " +
                       std::to_string(b.size()) + " bins (compute both with the same options)");
  if (!a.allFinite() || !b.allFinite())
    throw InvalidInput("histogram_distance: a histogram holds a non-finite value");
  switch (distance) {
    case HistogramDistance::l1:
      return (a - b).cwiseAbs().sum();
    case HistogramDistance::l2:
      return (a - b).norm();
    case HistogramDistance::chi_squared: {
      double s = 0.0;
      for (int k = 0; k < a.size(); ++k) {
        const double den = std::abs(a[k]) + std::abs(b[k]);
        if (den > 0.0) s += (a[k] - b[k]) * (a[k] - b[k]) / den;
      }
      return 0.5 * s;
    }
    case HistogramDistance::emd: {
      double s = 0.0, cumulative = 0.0;
      for (int k = 0; k < a.size(); ++k) {
        cumulative += a[k] - b[k];
        s += std::abs(cumulative);
      }
      return a.size() > 0 ? s / static_cast<double>(a.size()) : 0.0;
    }
  }
  return 0.0;
}

}  // namespace hskel
