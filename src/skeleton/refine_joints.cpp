#include "refine_joints.h"

#include <algorithm>
#include <thread>
#include <utility>

#include "hskel/reeb/resample_isocurve.h"

namespace hskel {
namespace {

// The fit's data: every corresponding curve of a branch, tied to the bone ending at the first joint at or
// past it.
FitJointsInput fit_input(const std::vector<JointSpec>& spec, const NumberedJoints& nj,
                         const Correspondence& corr, int max_points_per_curve) {
  FitJointsInput fin;
  for (const auto& J : nj.joints) fin.parent.push_back(J.parent);
  fin.initial = nj.positions;
  const int N = static_cast<int>(nj.positions.size());
  for (size_t b = 0; b < corr.branch.size(); ++b) {
    std::vector<std::pair<int, int>> chain;  // (t, joint index) of b's joints, in order along it
    for (size_t j = 0; j < spec.size(); ++j)
      if (!spec[j].removed && spec[j].branch == static_cast<int>(b) && spec[j].kind != JointKind::root)
        chain.emplace_back(spec[j].t, nj.index[j]);
    std::sort(chain.begin(), chain.end());
    for (size_t t = 0; t < corr.branch[b].size(); ++t) {
      int bone = -1;
      for (const auto& [tj, j] : chain)
        if (tj >= static_cast<int>(t)) {
          bone = j;
          break;
        }
      if (bone < 0 || nj.joints[bone].parent < 0) continue;
      FitJointsInput::Curve c;
      c.bone = bone;
      for (int k = 0; k < N; ++k)
        c.points.push_back(resample_isocurve(*corr.branch[b][t].curve[k], max_points_per_curve));
      fin.curves.push_back(std::move(c));
    }
  }
  return fin;
}

}  // namespace

RefinedJoints refine_joints(const std::vector<JointSpec>& spec, const NumberedJoints& nj,
                            const Correspondence& corr, const ExtractOptions::Refine& options, int threads) {
  RefinedJoints out;
  const int N = static_cast<int>(nj.positions.size());
  if (options.enabled) {
    const FitJointsInput fin = fit_input(spec, nj, corr, options.fit.max_points_per_curve);
    FitJointsOptions fit = options.fit;
    fit.num_threads =
        threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    out.fit = fit_joints(fin, fit);
    out.positions = out.fit.joints;
    out.bone_length = out.fit.bone_length;
    out.bone_length_spread = out.fit.max_relative_length_spread;
    return out;
  }
  out.positions = nj.positions;
  out.bone_length = Eigen::VectorXd::Zero(nj.joints.size());
  for (size_t j = 0; j < nj.joints.size(); ++j) {
    if (nj.joints[j].parent < 0) continue;
    double lo = 1e300, hi = 0.0, mean = 0.0;
    for (int k = 0; k < N; ++k) {
      const double l = (out.positions[k].row(j) - out.positions[k].row(nj.joints[j].parent)).norm();
      lo = std::min(lo, l), hi = std::max(hi, l), mean += l / N;
    }
    out.bone_length[j] = mean;
    if (mean > 0.0) out.bone_length_spread = std::max(out.bone_length_spread, (hi - lo) / mean);
  }
  return out;
}

}  // namespace hskel
