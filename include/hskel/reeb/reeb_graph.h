// Discrete Reeb graph of a function on a surface (SPEC stage 4, "Band connectivity"; paper §3.4).
//
// Levels. The uniform isovalues f_i = fmin + (fmax - fmin) i / n, i = 1 .. n - 1 (n = num_levels; f_i = i/n
// when f is normalised to [0, 1]; i = 0 and i = n are the extreme values themselves, whose level sets are
// points, represented by leaf nodes), plus, with include_critical_levels, one level just below and one just
// above the value of every saddle (critical_points.h). Every level is kept off the vertex values: a uniform
// level equal to some f(v) moves down by min(half the gap to the next lower vertex value, 1e-6 x range), a
// saddle level sits at most critical_level_offset x range from the saddle and at most half-way to the
// neighbouring vertex value. So the band between the two levels of a saddle holds no vertex except the ones
// with exactly the saddle's value: each saddle is alone in its band and the graph's key nodes sit at the
// saddle values. Extrema get no levels: their leaf node is the vertex itself.
//
// Nodes. One node per isocurve (level_sets.h) of every level. Bands: between consecutive levels a < b, the
// triangles whose f-range meets [a, b) are united across shared edges whose f-range meets it (union-find;
// each triangle is visited once per band it spans, O(F + number of level crossings) in all). A band component
// C has floor curves (at a) and ceiling curves (at b), holds some extrema and saddles, and, when it touches
// no mesh boundary, has the Euler characteristic chi(C) = sum of the PL indices of its vertices. Its part of
// the graph:
//   - no extremum, one floor curve or one ceiling curve: arcs from that curve to every curve on the other
//     side (a tube when both are single, a split or merge otherwise);
//   - one extremum and a single curve: a leaf node (kind minimum/maximum) at the extreme vertex, joined to
//     the curve. When the extreme vertex lies on a boundary loop that lies wholly in C (an open end of the
//     surface at constant f, e.g. a cut cylinder), the leaf is placed at the loop's centroid instead;
//   - anything else (several floor and ceiling curves, several extrema, ...): a `junction` node at the mean
//     of C's saddle vertices (or of its attachments when it has none), joined to every curve and leaf of C.
//   Handles hidden inside one band (a closed C whose chi is below 2 - #curves, the value of a sphere with
//   #curves holes) become (2 - #curves - chi) / 2 self-loops at a junction node, and a warning is reported:
//   loops are never dropped. On components touching the mesh boundary chi says nothing about handles; loops
//   made through several bands (the usual case, and every case when the saddles are bracketed by levels) are
//   exact everywhere.
//
// Absent data: vertices where f is NaN and the faces touching them are ignored (other components of the
// mesh). Key nodes have valence != 2; num_loops = #arcs - #nodes + #components (first Betti number).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"
#include "hskel/reeb/critical_points.h"
#include "hskel/reeb/level_sets.h"

namespace hskel {

struct ReebGraphOptions {
  // n: the uniform levels are fmin + (fmax - fmin) i / n for i = 1 .. n - 1. At least 2 [paper §3.4].
  int num_levels = 200;
  // Add a level just below and one just above every saddle value (see above) [paper §3.4: the critical
  // values as levels; bracketing them is hskel's]. false: the uniform levels alone.
  bool include_critical_levels = true;
  // Largest distance of a saddle level from its saddle value, as a fraction of the range of f (the level is
  // also never more than half-way to the neighbouring vertex value). In (0, 0.5] [hskel].
  double critical_level_offset = 1e-3;

  bool is_valid(std::string* why) const;
};

enum class ReebNodeKind {
  isocurve,  // a connected component of a level set
  minimum,   // leaf at a local minimum (the lower end of a branch)
  maximum,   // leaf at a local maximum
  junction   // a band component whose topology the levels do not resolve (several curves on both sides,
             // several extrema, hidden handles)
};

struct ReebNode {
  ReebNodeKind kind = ReebNodeKind::isocurve;
  int level = -1;   // isocurve: index into ReebGraph::levels
  int curve = -1;   // isocurve: index into levels[level].curves
  int vertex = -1;  // minimum/maximum: the extreme vertex; junction: its first saddle vertex (or -1)
  int band = -1;    // minimum/maximum/junction: the band, between levels band - 1 and band
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // curve centre, extreme vertex, or junction centre
  double value = 0.0;                                  // isovalue, f(vertex), or junction value
};

// An arc of the graph; lower has the smaller value (ties by node index). lower == upper for a self-loop.
struct ReebArc {
  int lower = -1;
  int upper = -1;
};

struct ReebLevel {
  double value = 0.0;
  int uniform_index = -1;  // i of the uniform level f_i, or -1 for a saddle level
  int saddle_vertex = -1;  // the saddle a critical level brackets, or -1
  std::vector<Isocurve> curves;
  std::vector<int> nodes;  // node of each curve
};

struct ReebGraph {
  std::vector<ReebLevel> levels;  // increasing value
  std::vector<ReebNode> nodes;
  std::vector<ReebArc> arcs;
  std::vector<std::vector<int>> adjacency;  // per node, its incident arcs (a self-loop appears twice)
  std::vector<int> key_nodes;               // nodes of valence != 2, increasing index
  int num_components = 0;                   // connected components of the graph
  int num_loops = 0;                        // #arcs - #nodes + #components
  int unresolved_loops = 0;                 // of those, the self-loops inferred inside single bands
  double min_value = 0.0, max_value = 0.0;  // range of the finite values of f on present faces
  CriticalVertices critical;                // classification of the vertices of f

  int valence(int node) const { return static_cast<int>(adjacency[node].size()); }
  // The other end of `arc` seen from `node`.
  int opposite(int arc, int node) const {
    return arcs[arc].lower == node ? arcs[arc].upper : arcs[arc].lower;
  }
  // The node of curve `curve` of level `level`.
  int node_of(int level, int curve) const { return levels[level].nodes[curve]; }
};

// The Reeb graph of f on mesh.
//   mesh     the surface (any genus, boundaries allowed, several components allowed)
//   f        #V function (NaN = absent vertex); any range, usually the harmonic field in [0, 1]
//   H, K     #V mean and Gaussian curvature integrated along the isocurves, or empty
// Throws InvalidInput when a field has the wrong size, f is infinite somewhere, f has no finite triangle or
// is constant there, or the options are invalid.
ReebGraph reeb_graph(const Mesh& mesh, const Eigen::VectorXd& f, const Eigen::VectorXd& H = {},
                     const Eigen::VectorXd& K = {}, const ReebGraphOptions& options = {},
                     const Reporter& reporter = silent_reporter());

// A maximal path of the graph whose inner nodes have valence 2.
struct ReebBranch {
  std::vector<int> nodes;  // in order; first and last are key nodes, the first has the smaller value
  std::vector<int> arcs;   // arcs[k] joins nodes[k] and nodes[k + 1]
  bool cycle = false;      // a loop through valence-2 nodes only (first == last, no key node on it)
};

// Splits the graph into branches: every arc belongs to exactly one branch; an isolated node is a branch of
// one node. A self-loop at a key node is a branch {k, k}.
std::vector<ReebBranch> reeb_branches(const ReebGraph& graph);

}  // namespace hskel
