#include "cut_limb_sections.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hskel/core/parallel_for.h"
#include "limb_sections.h"

namespace hskel {
namespace {

// The source's cap is searched for within this depth / sqrt(area): a cap is about a local radius deep.
constexpr double kSourceCapDepth = 0.1;
// The sections' lengths are first measured up to this many times the split saddle's distance from the tip.
constexpr int kSectionLengthReach = 2;
// A limb with fewer sections than this between its saddle and its cap keeps its isocurves of f.
constexpr int kLeastLimbSections = 3;

// The split saddle's distance from limb b's tip on pose k: the largest from the tip on the limb's loop of f
// limb_saddle_offset level spacings past the split saddle's value, or on its first corresponding isocurve. A
// limb whose branch of f is too short to hold an isocurve common to every pose (a short arm splitting off
// near its hand) borrows the distance from a mirror twin: twins' sections share distances. NaN when neither
// has isocurves.
double saddle_distance(const PipelinePoses& p, const HarmonicFields& fields, const ReebTrees& trees,
                       const Correspondence& corr, const ExtractOptions& options, int k, int b) {
  const int NB = static_cast<int>(corr.branch.size());
  const std::vector<int>& cls = corr.symmetry_class;
  int from = corr.branch[b].empty() ? -1 : b;
  for (int c = 0; c < NB && from < 0; ++c)
    if (c != b && cls[b] >= 0 && cls[c] == cls[b] && !corr.branch[c].empty()) from = c;
  if (from < 0) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd& d = fields.extremity_distance(k, trees.branches[from][0]);
  const Isocurve& first = *corr.branch[from][0].curve[k];
  if (options.correspondence.limb_saddle_offset > 0.0) {
    const ReebGraph& g = trees.graph[k];
    const double value =
        g.nodes[trees.tree[k].branches[from].nodes.front()].value +
        options.correspondence.limb_saddle_offset * (g.max_value - g.min_value) / options.reeb.num_levels;
    const std::vector<Isocurve> loops = level_set(*p.mesh[k], fields.f[k], value);
    const Isocurve* loop = nullptr;  // the limb's: nearest its first isocurve
    for (const Isocurve& c : loops)
      if (!loop || (c.center - first.center).squaredNorm() < (loop->center - first.center).squaredNorm())
        loop = &c;
    if (loop) return field_on_curve(*p.mesh[k], d, *loop).max;
  }
  return field_on_curve(*p.mesh[k], d, first).max;
}

// The split saddle's distance is intrinsic, so the same in every pose up to noise: the median over the poses,
// because one pose's first isocurve of f can sit far nearer the tip. NaN when no pose has one.
double median_saddle_distance(const PipelinePoses& p, const HarmonicFields& fields, const ReebTrees& trees,
                              const Correspondence& corr, const ExtractOptions& options, int b) {
  std::vector<double> all;
  for (int k = 0; k < p.N; ++k) {
    const double v = saddle_distance(p, fields, trees, corr, options, k, b);
    if (std::isfinite(v)) all.push_back(v);
  }
  if (all.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
  return all[all.size() / 2];
}

// Limb b's corresponding sections, from the body to its cap, replacing its isocurves of f; false (and nothing
// changed) when it has too few.
bool use_sections(const PipelinePoses& p, const HarmonicFields& fields, int b, double step,
                  Correspondence& corr, const Reporter& reporter) {
  const std::vector<std::vector<Isocurve>>& sections = corr.sections[b];
  size_t count = sections[p.R].size();
  for (int k = 0; k < p.N; ++k) count = std::min(count, sections[k].size());
  const int cap = std::min(static_cast<int>(count), cap_section(sections[p.R], step));
  if (static_cast<int>(count) - cap < kLeastLimbSections) {
    reporter.debug("branch " + std::to_string(b) + ": too short for limb sections, isocurves of f kept");
    return false;
  }
  std::vector<CorrespondingCurve> cs;
  for (int j = static_cast<int>(count) - 1; j >= cap; --j) {
    CorrespondingCurve c;
    c.uniform_index = kLimbSectionIndex - j;
    c.value = field_on_curve(p.reference(), fields.f[p.R], sections[p.R][j]).mean;
    for (int k = 0; k < p.N; ++k) c.curve.push_back(&sections[k][j]);
    cs.push_back(std::move(c));
  }
  reporter.debug("branch " + std::to_string(b) + ": " + std::to_string(cs.size()) +
                 " limb sections replace " + std::to_string(corr.branch[b].size()) + " isocurves of f");
  corr.branch[b] = std::move(cs);
  corr.limb[b] = true;
  return true;
}

}  // namespace

void cut_limb_sections(const PipelinePoses& p, const HarmonicFields& fields, const ReebTrees& trees,
                       const ExtractOptions& options, Correspondence& corr, const Reporter& reporter) {
  const int N = p.N, NB = static_cast<int>(corr.branch.size());
  const double step = options.correspondence.limb_section_step * std::sqrt(p.geo[p.R].area);
  std::vector<int> limbs;
  for (int b = 0; b < NB; ++b)
    if (trees.branches[b].size() == 1 && trees.tree[p.R].branches[b].parent >= 0) limbs.push_back(b);
  for (int b : limbs) corr.sections[b].resize(N);
  std::vector<int> at_saddle(NB, 0);  // the section at the split saddle
  for (int b : limbs) {
    const double d = median_saddle_distance(p, fields, trees, corr, options, b);
    at_saddle[b] = std::isfinite(d) ? static_cast<int>(std::floor(d / step)) : 0;
  }
  // Past the saddle while the limb stays a limb: the sections' lengths first (up to kSectionLengthReach times
  // the saddle's distance), for limb_section_ends, then the sections themselves up to each pose's end only,
  // which bounds the memory held.
  std::vector<std::vector<Isocurve>> source_sections(N);
  std::vector<std::vector<std::vector<double>>> lengths(NB, std::vector<std::vector<double>>(N));
  parallel_for(N, options.threads, [&](int k) {
    for (int b : limbs)
      for (const Isocurve& c : limb_sections(*p.mesh[k], fields.extremity_distance(k, trees.branches[b][0]),
                                             step, kSectionLengthReach * at_saddle[b]))
        lengths[b][k].push_back(c.length);
    source_sections[k] =
        limb_sections(*p.mesh[k], fields.source_distance(k), step,
                      static_cast<int>(kSourceCapDepth / options.correspondence.limb_section_step));
  });
  std::vector<std::vector<int>> ends(NB);
  for (int b : limbs)
    ends[b] =
        limb_section_ends(lengths[b], std::vector<int>(N, at_saddle[b]), options.correspondence.limb_growth);
  lengths.clear();
  parallel_for(N, options.threads, [&](int k) {
    for (int b : limbs)
      corr.sections[b][k] =
          limb_sections(*p.mesh[k], fields.extremity_distance(k, trees.branches[b][0]), step, ends[b][k],
                        trees.smoothed_H[k], p.geo[k].ops.gaussian_curvature);
  });
  for (int b : limbs) use_sections(p, fields, b, step, corr, reporter);
  const int cap = cap_section(source_sections[p.R], step);
  bool ok = cap < static_cast<int>(source_sections[p.R].size());
  for (int k = 0; k < N && ok; ++k) ok = source_sections[k][cap].length > 0.0;
  if (ok)
    for (int k = 0; k < N; ++k) corr.source_cap.push_back(source_sections[k][cap].center);
}

}  // namespace hskel
