// The rooted key-node tree of a Reeb graph (skeleton_tree.h): on a sphere with two horns and an unlabelled finger
// on its stem, the finger's branch is pruned and the stem is one branch ending at the horns' split.
#include "skeleton/skeleton_tree.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hskel/core/error.h"
#include "../reeb/reeb_fixtures.h"

namespace hskel {
namespace {

// The two-horned sphere with a finger pointing sideways and up (30 degrees above the horizon): under the height
// its tip is a maximum that is not a constraint, and its saddle splits the stem below the horns' saddle.
Mesh horns_and_bump() {
  const Mesh m = test::two_horns(5);
  Eigen::MatrixX3d V = m.V();
  const Eigen::Vector3d d = Eigen::Vector3d(0.0, 0.87, 0.5).normalized();
  for (int i = 0; i < V.rows(); ++i) {
    const Eigen::Vector3d p = V.row(i).transpose().normalized();
    V.row(i) *= 1.0 + 0.8 * std::exp(-(p - d).squaredNorm() / 0.04);
  }
  return Mesh(V, m.F());
}

struct Tips {
  int source = -1, left = -1, right = -1;
  int maxima = 0;
};

// The source at the minimum of f; the horn tips are the maxima farthest left and right.
Tips tips_of(const Mesh& m, const ReebGraph& g) {
  Tips t;
  for (const ReebNode& n : g.nodes) {
    if (n.kind == ReebNodeKind::minimum) t.source = n.vertex;
    if (n.kind != ReebNodeKind::maximum) continue;
    ++t.maxima;
    if (t.left < 0 || m.V()(n.vertex, 0) < m.V()(t.left, 0)) t.left = n.vertex;
    if (t.right < 0 || m.V()(n.vertex, 0) > m.V()(t.right, 0)) t.right = n.vertex;
  }
  return t;
}

TEST(SkeletonTree, UnlabelledSpurIsPrunedAndTheStemEndsAtTheSplit) {
  const Mesh m = horns_and_bump();
  const Eigen::VectorXd f = test::height(m, test::near_z());
  const ReebGraph g = reeb_graph(m, f);
  const Tips t = tips_of(m, g);
  ASSERT_EQ(t.maxima, 3) << "the horns and the finger";
  const SkeletonTree tree = skeleton_tree(g, t.source, {t.left, t.right});
  EXPECT_EQ(tree.unlabelled_leaves, 1);
  ASSERT_EQ(tree.branches.size(), 3u);
  const SkeletonBranch& stem = tree.branches[0];
  EXPECT_EQ(stem.parent, -1);
  EXPECT_EQ(stem.leaves, (std::vector<int>{0, 1}));
  EXPECT_EQ(stem.nodes.front(), tree.root_node);
  // The stem's far end is the split between the horns (near the top), not the finger's saddle (about half way
  // up): before the stem's two pieces were merged, the first piece ended at the finger.
  const ReebNode& end = g.nodes[stem.nodes.back()];
  EXPECT_GT(end.position.z(), 0.8);
  for (size_t b = 1; b < tree.branches.size(); ++b) {
    EXPECT_EQ(tree.branches[b].parent, 0);
    EXPECT_EQ(tree.branches[b].nodes.front(), stem.nodes.back());
    EXPECT_EQ(tree.branches[b].leaves.size(), 1u);
  }
  // Node lists run continuously along the graph: consecutive nodes are joined by an arc.
  for (const SkeletonBranch& b : tree.branches)
    for (size_t i = 0; i + 1 < b.nodes.size(); ++i) {
      bool joined = false;
      for (const ReebArc& a : g.arcs)
        joined |= (a.lower == b.nodes[i] && a.upper == b.nodes[i + 1]) ||
                  (a.upper == b.nodes[i] && a.lower == b.nodes[i + 1]);
      EXPECT_TRUE(joined) << "nodes " << b.nodes[i] << " and " << b.nodes[i + 1];
    }
}

TEST(SkeletonTree, MissingExtremityOrSourceThrows) {
  const Mesh m = test::two_horns(4);
  const ReebGraph g = reeb_graph(m, test::height(m, test::near_z()));
  const Tips t = tips_of(m, g);
  EXPECT_THROW(skeleton_tree(g, t.left, {t.right}), InvalidInput);    // the source is not a minimum
  EXPECT_THROW(skeleton_tree(g, t.source, {t.source}), InvalidInput);  // an extremity is not a maximum
  // The message names the extremity that is not a maximum (its index and vertex), not the ones that are.
  try {
    skeleton_tree(g, t.source, {t.left, t.source});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("extremity 1 (vertex " + std::to_string(t.source) + ")"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("0 (vertex"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace hskel
