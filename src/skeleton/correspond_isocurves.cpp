#include "correspond_isocurves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "cut_limb_sections.h"

namespace hskel {
namespace {

// A pose's isocurve on a shifted level must match ∫K dl better by this factor per level of shift: the same
// level is preferred.
constexpr double kLevelShiftPenalty = 0.1;

// Interior isocurve nodes of a branch that lie on uniform levels: uniform index -> node.
std::map<int, int> uniform_nodes(const ReebGraph& g, const SkeletonBranch& b) {
  std::map<int, int> out;
  for (size_t i = 1; i + 1 < b.nodes.size(); ++i) {
    const ReebNode& n = g.nodes[b.nodes[i]];
    if (n.kind != ReebNodeKind::isocurve) continue;
    const int u = g.levels[n.level].uniform_index;
    if (u >= 0) out[u] = b.nodes[i];
  }
  return out;
}

// The reference's isocurves of branch b on uniform levels that have a counterpart in every pose.
std::vector<CorrespondingCurve> branch_isocurves(const PipelinePoses& p, const ReebTrees& trees, int b,
                                                 int window) {
  const int N = p.N, R = p.R;
  std::vector<std::map<int, int>> un(N);
  for (int k = 0; k < N; ++k) un[k] = uniform_nodes(trees.graph[k], trees.tree[k].branches[b]);
  std::vector<CorrespondingCurve> out;
  for (const auto& [u, node0] : un[R]) {
    CorrespondingCurve c;
    c.uniform_index = u;
    c.value = trees.graph[R].nodes[node0].value;
    c.curve.assign(N, nullptr);
    c.curve[R] = &curve_of(trees.graph[R], node0);
    const double K0 = curve_of(trees.graph[R], node0).integral_K;
    bool complete = true;
    for (int k = 0; k < N && complete; ++k) {
      if (k == R) continue;
      double best = std::numeric_limits<double>::infinity();
      for (int w = -window; w <= window; ++w) {
        auto it = un[k].find(u + w);
        if (it == un[k].end()) continue;
        const Isocurve& ck = curve_of(trees.graph[k], it->second);
        const double d = std::abs(ck.integral_K - K0) * (1.0 + kLevelShiftPenalty * std::abs(w));
        if (d < best) best = d, c.curve[k] = &ck;
      }
      complete = c.curve[k] != nullptr;
    }
    if (complete) out.push_back(std::move(c));
  }
  return out;
}

// Symmetric leaf branches: their extremities share a symmetry group (a twin pair, or with distance groups an
// equal geodesic distance to the source) AND are mirror twins, with near-equal distance descriptors on the
// reference. The distance to the source alone groups a horse's tail with its hind legs.
std::vector<int> symmetry_classes(const HarmonicFields& fields, const ReebTrees& trees,
                                  double mirror_tolerance, const Reporter& reporter) {
  const int NB = static_cast<int>(trees.branches.size());
  std::vector<int> cls_of(NB, -1);
  std::map<int, std::vector<int>> by_group;
  for (int b = 0; b < NB; ++b)
    if (trees.branches[b].size() == 1)
      by_group[fields.constraints[trees.branches[b][0]].symmetry_group].push_back(b);
  int next = 0;
  for (const auto& [g, members] : by_group) {
    std::vector<int> firsts;  // first member of each class of this group
    for (int b : members) {
      int cls = -1;
      for (int f : firsts) {
        const Eigen::VectorXd& a = fields.reference.descriptor[trees.branches[b][0]];
        const Eigen::VectorXd& d = fields.reference.descriptor[trees.branches[f][0]];
        const double err = (a - d).norm() / std::max(d.norm(), 1e-300);
        reporter.debug("mirror test: branches " + std::to_string(b) + " and " + std::to_string(f) +
                       ": descriptor difference " + std::to_string(err));
        if (cls < 0 && err < mirror_tolerance) cls = cls_of[f];
      }
      if (cls < 0) cls = next++, firsts.push_back(b);
      cls_of[b] = cls;
    }
  }
  return cls_of;
}

}  // namespace

Correspondence correspond_isocurves(const PipelinePoses& p, const HarmonicFields& fields,
                                    const ReebTrees& trees, const ExtractOptions& options,
                                    const Reporter& reporter) {
  const int NB = static_cast<int>(trees.branches.size());
  Correspondence out;
  out.branch.resize(NB);
  for (int b = 0; b < NB; ++b)
    out.branch[b] = branch_isocurves(p, trees, b, options.correspondence.curvature_window);
  out.symmetry_class = symmetry_classes(fields, trees, options.constraints.mirror_tolerance, reporter);
  out.limb.assign(NB, false);
  out.sections.resize(NB);
  if (options.correspondence.limb_sections) cut_limb_sections(p, fields, trees, options, out, reporter);
  return out;
}

}  // namespace hskel
