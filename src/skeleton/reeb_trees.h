// Stage 4 of the extraction: the Reeb graph of every pose's harmonic function, its tree of key nodes rooted
// at the source, and the topological filter that gives every pose the same tree (paper §3.4, SPEC stage 4,
// skeleton_tree.h). The isocurves carry ∫H dl of the mean curvature smoothed at score.curvature_smoothing,
// which stage 6 compares, and ∫K dl, which stage 5 matches.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "harmonic_fields.h"
#include "hskel/core/reporter.h"
#include "hskel/reeb/reeb_graph.h"
#include "pipeline.h"
#include "skeleton_tree.h"

namespace hskel {

struct ReebTrees {
  std::vector<Eigen::VectorXd> smoothed_H;  // per pose, the mean curvature the isocurves integrate
  std::vector<ReebGraph> graph;             // per pose
  std::vector<SkeletonTree> tree;           // per pose, filtered: the consensus branches, in one order
  std::vector<std::vector<int>> branches;   // the consensus branches by leaf set (extremity indices)
  std::vector<bool> is_leaf;                // per branch: no branch leaves its far end
  std::vector<int> contracted;              // per pose, branches removed by the topological filter
};

// Throws InvalidInput naming the pose when its tree cannot be built, SolverFailure when the poses' graphs
// share no branch structure.
ReebTrees reeb_trees(const PipelinePoses& poses, const HarmonicFields& fields, const ExtractOptions& options,
                     const Reporter& reporter);

// The isocurve of a Reeb node of kind isocurve.
inline const Isocurve& curve_of(const ReebGraph& g, int node) {
  const ReebNode& n = g.nodes[node];
  return g.levels[n.level].curves[n.curve];
}

// A node's position: its isocurve's centre, or the node's own position (extremum, junction).
inline Eigen::Vector3d node_position(const ReebGraph& g, int node) {
  const ReebNode& n = g.nodes[node];
  return n.kind == ReebNodeKind::isocurve ? curve_of(g, node).center : n.position;
}

}  // namespace hskel
