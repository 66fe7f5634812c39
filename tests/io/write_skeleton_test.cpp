// The parent array of a graph skeleton (spanning_tree_parents), which lets a peer's graph read as a
// skeleton.json.
#include "hskel/io/write_skeleton.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"

namespace hskel {
namespace {

TEST(SpanningTreeParents, BreadthFirstFromEachComponentsLowestNode) {
  // A square 0-1-2-3-0 with a tail 2-4, and a separate edge 5-6, and a node 7 on its own.
  const std::vector<std::pair<int, int>> edges{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 2}, {6, 5}};
  const std::vector<int> parent = spanning_tree_parents(8, edges);
  EXPECT_EQ(parent, (std::vector<int>{-1, 0, 1, 0, 2, -1, 5, -1}));
  // Every node but a root has a parent on an edge with it, and a walk up ends at a root.
  for (int v = 0; v < 8; ++v) {
    int steps = 0;
    for (int u = v; parent[u] >= 0; u = parent[u]) ASSERT_LT(++steps, 8);
  }
}

TEST(SpanningTreeParents, EdgeOutOfRangeThrows) {
  EXPECT_THROW(spanning_tree_parents(3, {{0, 3}}), InvalidInput);
  EXPECT_THROW(spanning_tree_parents(3, {{-1, 0}}), InvalidInput);
  EXPECT_TRUE(spanning_tree_parents(0, {}).empty());
}

}  // namespace
}  // namespace hskel
