// Level sets of a piecewise-linear function by marching triangles (SPEC stage 4, "Level sets" and
// "Degenerate levels"; paper §3.4: isocurves, their length, centre, ∫H dl and ∫K dl).
//
// A level c crosses edge (a, b) when exactly one end is below c. Ties use simulation of simplicity: a vertex
// with f(v) == c counts as ABOVE c (f(v) >= c), the rule critical_vertices() uses too. Hence every triangle
// holds at most one segment of a level and the level set is a disjoint union of simple chains, whatever the
// input; only the geometry degenerates when c equals a vertex value (points then sit on that vertex), so
// callers that want clean curves keep c off the vertex values (reeb_graph() does).
//
// A crossing point is identified by its mesh edge; the segments of a level are chained through shared edges
// into closed loops, or into open polylines that end on a boundary edge (an edge with one present face).
// Each chain is one Isocurve. Orientation: walking along a curve, the region above the level is on the left
// when seen from outside (from the side of the face normals, counter-clockwise faces); on a mesh whose faces
// are not consistently oriented the majority of the curve's segments decides.
//
// Absent data: faces with a NaN value of f at a corner are skipped (the vertices outside the harmonic
// field's component). A non-manifold edge links only the first two segments found on it.
//
// H and K (per-vertex mean and Gaussian curvature, optional) are interpolated linearly along the edges and
// integrated along the curve with the trapezoid rule, which is exact for the PL interpolant.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/mesh/mesh.h"

namespace hskel {

struct Isocurve {
  double value = 0.0;       // the isovalue c
  Eigen::MatrixX3d points;  // #P by 3 crossing points in order along the curve
  std::vector<int> edges;   // #P mesh edge of each point
  std::vector<double> t;    // #P point = (1 - t) V(E(e,0)) + t V(E(e,1)), t in (0, 1]
  std::vector<int> faces;   // #S faces crossed; segment k joins points k and k+1 (mod #P when closed)
  bool closed = false;      // a loop (#S = #P); otherwise an open polyline ending on boundary edges
                            // (#S = #P - 1)
  double length = 0.0;      // ∫ dl
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // length-weighted centroid of the segments (the mean of
                                                     // the points when the length is 0)
  double integral_H = 0.0;                           // ∫ H dl (0 when H was not given)
  double integral_K = 0.0;                           // ∫ K dl (0 when K was not given)
};

// The isocurves of f = value.
//   mesh   the surface
//   f      #V function values (NaN = absent vertex)
//   value  the isovalue
//   H, K   #V or empty: per-vertex fields integrated along the curves
// Throws InvalidInput when f, H or K has the wrong size, or f holds an infinite value.
std::vector<Isocurve> level_set(const Mesh& mesh, const Eigen::VectorXd& f, double value,
                                const Eigen::VectorXd& H = {}, const Eigen::VectorXd& K = {});

// The isocurves of many isovalues at once: result[i] holds the curves of values[i] (any order, duplicates
// allowed). Each triangle is visited only for the levels inside its f-range, so the cost is
// O(F log n + number of segments), not O(F n).
// Same inputs and exceptions as level_set().
std::vector<std::vector<Isocurve>> level_sets(const Mesh& mesh, const Eigen::VectorXd& f,
                                              const std::vector<double>& values,
                                              const Eigen::VectorXd& H = {}, const Eigen::VectorXd& K = {});

}  // namespace hskel
