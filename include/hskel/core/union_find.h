// Disjoint sets with path halving; the smaller index becomes the root, so roots are deterministic.
// Used for mesh components, fans around a vertex, band components of the Reeb graph.
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

namespace hskel {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace hskel
