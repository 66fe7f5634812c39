#include "skeleton_tree.h"

#include <algorithm>
#include <map>
#include <queue>
#include <set>

#include "hskel/core/error.h"

namespace hskel {

int SkeletonTree::find(const std::vector<int>& leaves) const {
  for (size_t b = 0; b < branches.size(); ++b)
    if (branches[b].leaves == leaves) return static_cast<int>(b);
  return -1;
}

SkeletonTree skeleton_tree(const ReebGraph& g, int source_vertex, const std::vector<int>& extremity_vertices) {
  SkeletonTree t;
  std::map<int, int> label_of_vertex;
  for (size_t l = 0; l < extremity_vertices.size(); ++l) label_of_vertex[extremity_vertices[l]] = static_cast<int>(l);
  std::map<int, int> label_of_node;
  for (size_t n = 0; n < g.nodes.size(); ++n) {
    const ReebNode& node = g.nodes[n];
    if (node.kind == ReebNodeKind::minimum && node.vertex == source_vertex) t.root_node = static_cast<int>(n);
    if (node.kind == ReebNodeKind::maximum) {
      auto it = label_of_vertex.find(node.vertex);
      if (it != label_of_vertex.end()) label_of_node[static_cast<int>(n)] = it->second;
    }
  }
  if (t.root_node < 0)
    throw InvalidInput("skeleton tree: the source vertex " + std::to_string(source_vertex) +
                       " is not a minimum of the harmonic function");
  if (label_of_node.size() != extremity_vertices.size()) {
    std::set<int> found;
    for (const auto& [node, label] : label_of_node) found.insert(label);
    std::string which;
    int missing = 0;
    for (size_t l = 0; l < extremity_vertices.size(); ++l)
      if (!found.count(static_cast<int>(l))) {
        which += (which.empty() ? "" : ", ") + std::to_string(l) + " (vertex " + std::to_string(extremity_vertices[l]) + ")";
        ++missing;
      }
    throw InvalidInput("skeleton tree: " + std::string(missing == 1 ? "extremity " : "extremities ") + which +
                       (missing == 1 ? " is not a maximum" : " are not maxima") +
                       " of the harmonic function (a constraint another one overrides: two extremities on one limb?)");
  }

  // Branches between key nodes, traversed from the root (breadth first) to orient them.
  const std::vector<ReebBranch> rb = reeb_branches(g);
  std::map<int, std::vector<int>> at_key;  // key node -> incident reeb branches
  for (size_t b = 0; b < rb.size(); ++b) {
    if (rb[b].cycle || rb[b].nodes.size() < 2) {
      if (rb[b].cycle) ++t.dropped_loops;
      continue;
    }
    at_key[rb[b].nodes.front()].push_back(static_cast<int>(b));
    if (rb[b].nodes.back() != rb[b].nodes.front()) at_key[rb[b].nodes.back()].push_back(static_cast<int>(b));
  }
  std::vector<bool> used(rb.size(), false);
  std::set<int> visited{t.root_node};
  struct Item {
    int key, parent_branch;
  };
  std::queue<Item> q;
  q.push({t.root_node, -1});
  std::vector<int> key_of_branch_end;  // far key node of each tree branch
  while (!q.empty()) {
    const Item it = q.front();
    q.pop();
    for (int b : at_key[it.key]) {
      if (used[b]) continue;
      used[b] = true;
      std::vector<int> nodes = rb[b].nodes;
      if (nodes.front() != it.key) std::reverse(nodes.begin(), nodes.end());
      const int far = nodes.back();
      if (far == it.key || visited.count(far)) {
        ++t.dropped_loops;  // closes a cycle: cut it
        continue;
      }
      visited.insert(far);
      SkeletonBranch sb;
      sb.nodes = std::move(nodes);
      sb.parent = it.parent_branch;
      t.branches.push_back(std::move(sb));
      key_of_branch_end.push_back(far);
      q.push({far, static_cast<int>(t.branches.size()) - 1});
    }
  }
  // Leaf sets bottom-up (children come after their parent in BFS order).
  for (int b = static_cast<int>(t.branches.size()) - 1; b >= 0; --b) {
    auto it = label_of_node.find(key_of_branch_end[b]);
    if (it != label_of_node.end()) t.branches[b].leaves.push_back(it->second);
    std::sort(t.branches[b].leaves.begin(), t.branches[b].leaves.end());
    const int p = t.branches[b].parent;
    if (p >= 0) t.branches[p].leaves.insert(t.branches[p].leaves.end(), t.branches[b].leaves.begin(),
                                            t.branches[b].leaves.end());
  }
  // Prune branches with no labelled leaf below them (maxima that are not constraints).
  std::vector<int> remap(t.branches.size(), -1);
  std::vector<SkeletonBranch> kept;
  for (size_t b = 0; b < t.branches.size(); ++b) {
    if (t.branches[b].leaves.empty()) {
      const bool leaf = std::none_of(t.branches.begin(), t.branches.end(),
                                     [&](const SkeletonBranch& c) { return c.parent == static_cast<int>(b); });
      if (leaf) ++t.unlabelled_leaves;
      continue;
    }
    remap[b] = static_cast<int>(kept.size());
    SkeletonBranch sb = t.branches[b];
    sb.parent = sb.parent >= 0 ? remap[sb.parent] : -1;
    std::sort(sb.leaves.begin(), sb.leaves.end());
    kept.push_back(std::move(sb));
  }
  t.branches = std::move(kept);
  // A branch left with a single child once the unlabelled spurs are gone (a small maximum off the neck, a
  // boundary loop's saddle on the head) continues into that child: one branch, whose far end is the child's.
  // Kept apart, the first piece carried the leaf set and ended at the spur's saddle, so the junction of the
  // limbs below sat there (the wolf's shoulders' junction on its head).
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t b = 0; b < t.branches.size() && !merged; ++b) {
      int only = -1, count = 0;
      for (size_t c = 0; c < t.branches.size(); ++c)
        if (t.branches[c].parent == static_cast<int>(b)) only = static_cast<int>(c), ++count;
      if (count != 1) continue;
      SkeletonBranch& pb = t.branches[b];
      const SkeletonBranch& cb = t.branches[only];
      pb.nodes.insert(pb.nodes.end(), cb.nodes.begin() + (cb.nodes.front() == pb.nodes.back() ? 1 : 0),
                      cb.nodes.end());
      pb.leaves = cb.leaves;
      for (auto& x : t.branches)
        if (x.parent == only) x.parent = static_cast<int>(b);
      t.branches.erase(t.branches.begin() + only);
      for (auto& x : t.branches)
        if (x.parent > only) --x.parent;
      merged = true;
    }
  }
  return t;
}

std::vector<std::vector<int>> consensus_leaf_sets(const std::vector<SkeletonTree>& trees) {
  if (trees.empty()) return {};
  std::vector<std::vector<int>> common;
  for (const auto& b : trees[0].branches) {
    bool everywhere = true;
    for (size_t k = 1; k < trees.size() && everywhere; ++k) everywhere = trees[k].find(b.leaves) >= 0;
    if (everywhere && std::find(common.begin(), common.end(), b.leaves) == common.end()) common.push_back(b.leaves);
  }
  std::sort(common.begin(), common.end(), [](const std::vector<int>& a, const std::vector<int>& b) {
    return a.size() != b.size() ? a.size() > b.size() : a < b;
  });
  return common;
}

SkeletonTree filter_tree(const SkeletonTree& tree, const std::vector<std::vector<int>>& keep) {
  SkeletonTree out;
  out.root_node = tree.root_node;
  out.dropped_loops = tree.dropped_loops;
  out.unlabelled_leaves = tree.unlabelled_leaves;
  std::vector<int> index_in_tree;
  for (const auto& leaves : keep) {
    const int b = tree.find(leaves);
    if (b < 0) throw InvalidInput("filter_tree: a consensus branch is missing from a pose's tree");
    index_in_tree.push_back(b);
  }
  for (size_t i = 0; i < keep.size(); ++i) {
    SkeletonBranch sb = tree.branches[index_in_tree[i]];
    // New parent: the nearest kept ancestor.
    int p = sb.parent;
    int new_parent = -1;
    while (p >= 0 && new_parent < 0) {
      for (size_t j = 0; j < keep.size(); ++j)
        if (index_in_tree[j] == p) new_parent = static_cast<int>(j);
      if (new_parent < 0) p = tree.branches[p].parent;
    }
    sb.parent = new_parent;
    out.branches.push_back(std::move(sb));
  }
  return out;
}

}  // namespace hskel
