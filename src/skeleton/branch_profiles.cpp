#include "branch_profiles.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "end_margins.h"

namespace hskel {
namespace {

// The Gaussian smoothing ignores samples farther than this many sigmas.
constexpr double kSmoothingCutoff = 3.0;

double mean_H(const Isocurve& c) { return c.length > 0.0 ? c.integral_H / c.length : 0.0; }

// Gaussian smoothing of x over arc length s (sigma <= 0: unchanged).
std::vector<double> smooth(const std::vector<double>& x, const std::vector<double>& s, double sigma) {
  if (!(sigma > 0.0)) return x;
  std::vector<double> out(x.size(), 0.0);
  for (size_t t = 0; t < x.size(); ++t) {
    double sum = 0.0, w = 0.0;
    for (size_t u = 0; u < x.size(); ++u) {
      const double z = (s[u] - s[t]) / sigma;
      if (std::abs(z) > kSmoothingCutoff) continue;
      const double g = std::exp(-0.5 * z * z);
      sum += g * x[u], w += g;
    }
    out[t] = sum / w;
  }
  return out;
}

// D at every curve of a branch, before smoothing.
std::vector<double> curvature_change(const PipelinePoses& p, const std::vector<CorrespondingCurve>& curves,
                                     const ExtractOptions::Score& o) {
  std::vector<double> D(curves.size(), 0.0);
  for (size_t t = 0; t < curves.size(); ++t) {
    const double h0 = mean_H(*curves[t].curve[p.R]);
    std::vector<double> change;
    for (int k = 0; k < p.N; ++k)
      if (k != p.R) change.push_back(std::abs(mean_H(*curves[t].curve[k]) - h0));
    if (change.empty()) continue;
    if (o.curvature_change == CurvatureChange::mean) {
      D[t] = std::accumulate(change.begin(), change.end(), 0.0) / static_cast<double>(change.size());
    } else {
      std::sort(change.rbegin(), change.rend());
      D[t] = change[std::min(o.curvature_outlier_poses, std::max(0, static_cast<int>(change.size()) - 2))];
    }
  }
  return D;
}

// A at every curve of a branch, before smoothing, in degrees: windows of articulation_window local radii
// before and after the curve; on a limb the window after it (towards the tip) may be as short as
// articulation_tip_window of that.
std::vector<double> articulation_change(const PipelinePoses& p, const std::vector<CorrespondingCurve>& curves,
                                        const std::vector<double>& arc, const std::vector<double>& radius,
                                        bool limb, const ExtractOptions::Score& o) {
  const int T = static_cast<int>(curves.size());
  std::vector<double> A(T, 0.0);
  auto centre = [&](int k, int u) { return curves[u].curve[k]->center; };
  const double after_fraction = limb ? o.articulation_tip_window : 1.0;
  for (int t = 0; t < T; ++t) {
    const double w = o.articulation_window * radius[t];
    int lo = t, hi = t;
    while (lo > 0 && arc[t] - arc[lo] < w) --lo;
    while (hi < T - 1 && arc[hi] - arc[t] < w) ++hi;
    if (arc[t] - arc[lo] < w || arc[hi] - arc[t] < after_fraction * w) continue;
    const Eigen::Vector3d before0 = centre(p.R, t) - centre(p.R, lo),
                          after0 = centre(p.R, hi) - centre(p.R, t);
    for (int k = 0; k < p.N; ++k) {
      if (k == p.R) continue;
      const Eigen::Vector3d beforek = centre(k, t) - centre(k, lo), afterk = centre(k, hi) - centre(k, t);
      if (before0.norm() == 0.0 || beforek.norm() == 0.0 || after0.norm() == 0.0 || afterk.norm() == 0.0)
        continue;
      const Eigen::Vector3d aligned = Eigen::Quaterniond::FromTwoVectors(before0, beforek) * after0;
      const double c = aligned.normalized().dot(afterk.normalized());
      A[t] = std::max(A[t], std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
    }
  }
  return A;
}

}  // namespace

std::vector<BranchProfile> branch_profiles(const PipelinePoses& p, const Correspondence& corr,
                                           const ExtractOptions::Score& o) {
  const int NB = static_cast<int>(corr.branch.size());
  std::vector<BranchProfile> out(NB);
  double Dmax = 0.0;
  for (int b = 0; b < NB; ++b) {
    const std::vector<CorrespondingCurve>& curves = corr.branch[b];
    const int T = static_cast<int>(curves.size());
    BranchProfile& bp = out[b];
    bp.arc.assign(T, 0.0);
    bp.radius.assign(T, 0.0);
    for (int t = 0; t < T; ++t) {
      const Isocurve& c0 = *curves[t].curve[p.R];
      bp.radius[t] = c0.length / (2.0 * M_PI) / p.unit;
      if (t > 0) bp.arc[t] = bp.arc[t - 1] + (c0.center - curves[t - 1].curve[p.R]->center).norm() / p.unit;
    }
    bp.D = smooth(curvature_change(p, curves, o), bp.arc, o.smoothing);
    bp.A = smooth(articulation_change(p, curves, bp.arc, bp.radius, corr.limb[b], o), bp.arc, o.smoothing);
    for (double d : bp.D) Dmax = std::max(Dmax, d);
    // A limb's last section is its tip.
    bp.margin = end_margins(bp.arc, bp.radius, o.end_margin, o.end_margin_taper,
                            corr.limb[b] ? o.pointed_tip_ratio : 0.0);
  }
  for (BranchProfile& bp : out) {
    bp.score.resize(bp.arc.size());
    for (size_t t = 0; t < bp.arc.size(); ++t)
      bp.score[t] = bp.margin[t] * ((Dmax > 0.0 ? bp.D[t] / Dmax : 0.0) +
                                    o.articulation_weight * bp.A[t] / o.articulation_scale_degrees);
  }
  return out;
}

}  // namespace hskel
