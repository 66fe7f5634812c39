// Critical vertices of a piecewise-linear function on a triangle mesh (SPEC stage 4, "Critical vertices of a
// PL function"; paper §3.4 takes the critical values as extra isovalues of the Reeb graph).
//
// Ties are broken by "simulation of simplicity": u is above v when f(u) > f(v), or f(u) == f(v) and u > v.
// This total order is the one level_sets() uses (a vertex with f(v) == c counts as above the level c), so the
// classification and the level sets always agree, even on meshes with many equal values (f = z on a grid).
//
// Classification walks the link of v (its one-ring in cyclic order, built from the faces around v) and
// counts the sign changes of f(u) - f(v):
//   interior vertex, link a cycle:   0 changes -> minimum (all above) or maximum (all below),
//                                    2 -> regular, 2k >= 4 -> saddle of multiplicity k - 1.
//   boundary vertex, link a path:    s changes counted along the path (no wrap-around). The rule is the
//                                    interior rule applied to the surface doubled across its boundary, where
//                                    the link becomes the path followed by its mirror image and has 2s
//                                    changes: 0 -> minimum or maximum, 1 -> regular, s >= 2 -> saddle of
//                                    multiplicity s - 1. (A boundary "saddle" may leave the number of
//                                    level-set components unchanged, e.g. where an arc along a constant
//                                    boundary closes into a loop; the Reeb graph does not rely on that, it
//                                    only adds levels around saddles.)
//   several fans (non-manifold vertex, or faces removed around v): extremum when every neighbour lies on one
//                                    side, otherwise a saddle of multiplicity (sum over fans of the fan's
//                                    multiplicity) + (fans - 1) when that is >= 1, regular otherwise.
// Absent data: a vertex whose f is NaN, or that is in no face, is `absent`; faces with a NaN corner are
// ignored (their vertices then have a path, not a cycle, as link).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/mesh/mesh.h"

namespace hskel {

enum class CriticalType { regular, minimum, maximum, saddle, absent };

// Simulation-of-simplicity order of vertices: true when u is above v.
inline bool sos_above(const Eigen::VectorXd& f, int u, int v) {
  return f[u] > f[v] || (f[u] == f[v] && u > v);
}

struct CriticalVertex {
  int vertex = -1;
  CriticalType type = CriticalType::regular;
  int multiplicity = 0;      // 1 for an extremum, k - 1 for a saddle (see above)
  double value = 0.0;        // f(vertex)
  bool on_boundary = false;  // the link is not a single cycle
};

struct CriticalVertices {
  std::vector<CriticalType> type;  // #V classification of every vertex
  std::vector<int> multiplicity;   // #V 0 regular/absent, 1 extremum, k - 1 saddle
  std::vector<bool> on_boundary;   // #V the link of the vertex is not a single cycle (boundary, holes, pinch)
  std::vector<CriticalVertex> critical;  // the non-regular, non-absent vertices in increasing SoS order
  int num_minima = 0;
  int num_maxima = 0;
  int num_saddles = 0;  // saddle vertices (not weighted by multiplicity)

  // PL index of v: +1 for an extremum, -multiplicity for a saddle, 0 otherwise. On a closed surface the sum
  // over the vertices of a region f^-1[a, b) is the Euler characteristic of that region (Banchoff).
  int index(int v) const;
};

// Classifies every vertex of `mesh` for the function f (#V, NaN = absent).
// Throws InvalidInput when f.size() != #V or f holds an infinite value.
CriticalVertices critical_vertices(const Mesh& mesh, const Eigen::VectorXd& f);

}  // namespace hskel
