// Intrinsic Delaunay triangulation (Bobenko and Springborn 2007; Fisher et al. 2007, "An algorithm for the
// construction of intrinsic Delaunay triangulations with applications to digital geometry processing").
//
// The same surface and the same vertices, but its edges are re-chosen by flips, measured by their length
// along the surface, until every interior edge is Delaunay (its two opposite angles sum to at most pi). Its
// cotan Laplacian has no negative weights, so the Poisson, harmonic and heat-geodesic solves give the same
// functions on a sculpted mesh full of obtuse slivers as on a clean remeshing of it. On the shared poses as
// given, many of whose faces are obtuse, heat-method distances fell short of the exact polyhedral geodesics
// at the far end, more than on the poses remeshed, which moved every joint placed by distance along a limb;
// through this triangulation they are as accurate as on the remeshings (measured: docs/tuning-log.md).
//
// Extrinsic quantities (mean curvature from L x, normals) stay on the mesh's own triangles: an intrinsic edge is
// a geodesic across faces, not a segment in space.
//
// Written by hand: no library in Debian provides it (CGAL's intrinsic mode is internal to its GPL heat method).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>

#include "hskel/mesh/mesh.h"

namespace hskel {

struct IntrinsicTriangulation {
  Eigen::MatrixX3i F;  // #F by 3 vertex indices, counter-clockwise as in the mesh (after flips an edge may join
                       // a vertex to itself or two faces may share two edges: the faces are kept by corner)
  Eigen::MatrixX3d l;  // #F by 3 intrinsic length of the side from corner k to corner (k + 1) % 3
  int flips = 0;       // edges flipped
};

struct IntrinsicDelaunayOptions {
  // An edge is flipped when the cotangents of its opposite angles sum to less than -tolerance [hskel].
  double tolerance = 1e-10;
  // Upper bound on flips, in flips per edge [hskel]: the algorithm terminates on its own; this guards
  // round-off.
  int max_flips_per_edge = 50;

  bool is_valid(std::string* why) const;
};

// Flips the mesh's interior manifold edges until all are Delaunay. Boundary and non-manifold edges, and edges
// whose two faces are not consistently oriented, are never flipped; nor are two faces that share a second edge.
// Degenerate faces (zero area) are kept as they are and never flipped across. Throws InvalidInput for invalid options.
IntrinsicTriangulation intrinsic_delaunay(const Mesh& mesh, const IntrinsicDelaunayOptions& options = {});

// The triangulation's own lengths: the mesh's faces and edge lengths, no flip.
IntrinsicTriangulation extrinsic_triangulation(const Mesh& mesh);

// Cotan Laplacian (same convention as cotan_laplacian: L = -Delta, PSD, L 1 = 0) of a triangulation given by
// lengths, num_vertices by num_vertices. Degenerate faces contribute nothing.
Eigen::SparseMatrix<double> cotan_laplacian(const IntrinsicTriangulation& T, int num_vertices);

// Half the cotangent of the angle at each corner (#F by 3), from the lengths; 0 for degenerate faces.
Eigen::MatrixX3d half_cotangents(const IntrinsicTriangulation& T);

// A triangle laid out in the plane from its side lengths: its first corner at the origin, its second at (base, 0);
// the third corner, from_first and from_second away from them, at y >= 0 ((0, 0) when base is 0).
Eigen::Vector2d third_corner(double base, double from_first, double from_second);

// Area of each face (#F), from the lengths (Heron); 0 for degenerate faces.
Eigen::VectorXd face_areas(const IntrinsicTriangulation& T);

// Mean edge length weighted by area: sum over faces of area x mean side / total area (0 when every face is
// degenerate). On a uniform mesh it is the mean edge length; on a mesh with small faces crowded into its
// details (a sculpted face and paws) it is the spacing over most of the surface, where the count-weighted
// mean is not (measured: docs/tuning-log.md).
double area_weighted_edge_length(const IntrinsicTriangulation& T);

}  // namespace hskel
