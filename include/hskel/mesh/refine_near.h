// Local refinement: edges longer than `max_edge` that pass within `reach` of one of the `centres` are
// split at their midpoint, longest first, until none is left, by Rivara's longest-edge bisection: an edge is split
// once it is the longest edge of each of its faces, and a face whose longest edge is another has that one split
// first (so the refinement may reach a little beyond `reach`). Splitting an edge splits its one or two faces in
// two, so the mesh stays conforming and keeps its surface (every new vertex lies on an old face), and the angles
// stay bounded away from 0.
//
// Used to resolve the harmonic field's constraint discs where the mesh is coarser than them
// (harmonic_field.h): a Dirichlet disc that holds only its centre vertex behaves like a point, whose field
// depends on the mesh's spacing there.
//
// Written by hand: CGAL's isotropic remeshing can be restricted to a face patch, but it is behind the optional
// GPL target and moves the vertices it keeps.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/mesh/mesh.h"

namespace hskel {

struct RefinedMesh {
  Mesh mesh;             // vertices 0..#V-1 are the input's, in order; new vertices follow
  int added = 0;         // vertices added
};

// centres  vertex indices of `mesh`
// reach    distance from a centre (straight line, to the closest point of an edge) within which edges are refined
// max_edge longest edge left there; must be > 0
// Throws InvalidInput for a centre out of range or a non-positive max_edge. Returns the input unchanged
// (added = 0) when no edge needs splitting.
RefinedMesh refine_near(const Mesh& mesh, const std::vector<int>& centres, double reach, double max_edge);

}  // namespace hskel
