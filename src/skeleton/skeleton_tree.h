// The tree of key nodes of a pose's Reeb graph, and the topological filter (SPEC stage 4, paper §3.4
// "Topological filter" and "Eliminating the ambiguity").
//
// Tree. The Reeb graph of the harmonic f of a genus-0 pose is a tree whose root is the source (f = 0) and whose
// leaves are the extremities (maximum principle). Its key nodes (valence != 2) are joined by branches; the
// tree is rooted at the source. A leaf is labelled by the index of its extremity (the same index in every
// pose, since every pose uses the reference's constraints). Extra loops (handles, genus > 0) are cut: the
// branch closing a cycle is dropped and counted in `dropped_loops`, so a genus-1 pose never crashes.
//
// Labels. Each branch is named by its leaf set: the sorted labels of the extremities below it. In a rooted
// tree with labelled leaves that name is unique, and it is the same material part in every pose: the branch
// above the neck holds every leaf but none, a leg's branch holds that leg's tip only. Left and right are
// distinct labels, so the branch labelling is consistent across poses exactly when the extremity labels are.
//
// Topological filter. Two nearby saddles in one pose and a single saddle in another (legs splitting at
// slightly different heights) give trees that differ by a short internal branch. The consensus keeps the
// leaf sets present in every pose; branches whose leaf set is not in the consensus are contracted, which
// merges their two key nodes. After that every pose has the same tree (the consensus tree).
#pragma once

#include <string>
#include <vector>

#include "hskel/reeb/reeb_graph.h"

namespace hskel {

struct SkeletonBranch {
  std::vector<int> nodes;   // Reeb nodes from the end nearer the root to the far end (both key nodes)
  std::vector<int> leaves;  // sorted extremity labels below the branch (its name)
  int parent = -1;          // branch above (nearer the root), -1 for the root branch
};

struct SkeletonTree {
  std::vector<SkeletonBranch> branches;
  int root_node = -1;          // Reeb node of the source
  int dropped_loops = 0;       // branches cut to make the graph a tree
  int unlabelled_leaves = 0;   // maxima that are not constraint vertices (pruned with their branch)

  // The branch named `leaves`, or -1.
  int find(const std::vector<int>& leaves) const;
};

// Builds the rooted tree. extremity_vertices[l] is the vertex of the extremity labelled l. Throws
// InvalidInput when the source is not a node of the graph or a labelled extremity is missing from it.
SkeletonTree skeleton_tree(const ReebGraph& graph, int source_vertex, const std::vector<int>& extremity_vertices);

// The leaf sets present in every tree (the consensus), sorted by size then lexicographically.
std::vector<std::vector<int>> consensus_leaf_sets(const std::vector<SkeletonTree>& trees);

// Contracts every branch whose leaf set is not in `keep`: the nodes of a contracted branch are dropped and
// its children hang from its parent. The result has exactly the branches named in `keep`, in that order
// (branches named in keep but missing from the tree throw InvalidInput).
SkeletonTree filter_tree(const SkeletonTree& tree, const std::vector<std::vector<int>>& keep);

}  // namespace hskel
