#include "reeb_trees.h"

#include <cmath>
#include <string>

#include "hskel/core/error.h"
#include "hskel/core/parallel_for.h"
#include "hskel/geometry/heat_smooth.h"

namespace hskel {

ReebTrees reeb_trees(const PipelinePoses& p, const HarmonicFields& fields, const ExtractOptions& options,
                     const Reporter& reporter) {
  const int N = p.N;
  ReebTrees out;
  out.smoothed_H.resize(N);
  parallel_for(N, options.threads, [&](int k) {
    const double scale = options.score.curvature_smoothing * std::sqrt(p.geo[k].area);
    out.smoothed_H[k] = heat_smooth(p.geo[k].ops.L, p.geo[k].ops.vertex_area, p.geo[k].ops.mean_curvature,
                                    scale * scale, &p.geo[k].ops.elimination_order);
  });
  out.graph.resize(N);
  out.tree.resize(N);
  parallel_for(N, options.threads, [&](int k) {
    out.graph[k] =
        reeb_graph(*p.mesh[k], fields.f[k], out.smoothed_H[k], p.geo[k].ops.gaussian_curvature, options.reeb);
    try {
      out.tree[k] =
          skeleton_tree(out.graph[k], fields.pose[k].source.vertex, fields.pose[k].extremity_vertices);
    } catch (const InvalidInput& e) {
      throw InvalidInput(pose_name(k) + ": " + e.what());
    }
  });
  for (int k = 0; k < N; ++k)
    if (out.tree[k].dropped_loops > 0)
      reporter.warn(
          pose_name(k) + ": the Reeb graph has " + std::to_string(out.tree[k].dropped_loops) +
          " loop(s) (a handle, genus > 0); the branch closing each loop is left out of the skeleton");
  reporter.progress("reeb graph", 1.0);
  out.branches = consensus_leaf_sets(out.tree);
  if (out.branches.empty() || out.branches.front().size() != fields.constraints.size())
    throw SolverFailure("the poses' Reeb graphs share no common branch structure");
  out.contracted.resize(N);
  for (int k = 0; k < N; ++k) {
    out.contracted[k] = static_cast<int>(out.tree[k].branches.size() - out.branches.size());
    out.tree[k] = filter_tree(out.tree[k], out.branches);
  }
  const int NB = static_cast<int>(out.branches.size());
  out.is_leaf.assign(NB, true);
  for (int b = 0; b < NB; ++b)
    if (out.tree[p.R].branches[b].parent >= 0) out.is_leaf[out.tree[p.R].branches[b].parent] = false;
  return out;
}

}  // namespace hskel
