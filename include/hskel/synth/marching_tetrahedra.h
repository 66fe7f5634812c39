// Iso-surface extraction of an implicit function by marching tetrahedra on a regular grid, followed by an
// optional quality relaxation (tangential Laplacian smoothing + projection back onto the zero level set).
//
// Hand-written on purpose: among the dependencies at hand only CGAL meshes implicit surfaces (Mesh_3 /
// Surface_mesher), and CGAL is confined to the optional GPL target (STYLE.md "CMake"); the core library and
// the synthetic test figure must not depend on it.
//
// Method. Every grid cube is split into 6 tetrahedra sharing the cube diagonal from corner (0,0,0) to
// corner (1,1,1) (the Kuhn / Freudenthal triangulation). The split is the same in every cube, so the
// tetrahedra of neighbouring cubes share faces and edges exactly and the piecewise-linear interpolant of the
// samples is continuous; its zero set is a closed 2-manifold as long as no sample is exactly zero (samples
// with |phi| < zero_nudge are moved to +zero_nudge) and phi > 0 on the grid's boundary. A surface vertex is
// created once per crossed tetrahedron edge (cube edges, face diagonals, cube diagonal) and shared through a
// hash of the edge's two grid-node ids, so the output is indexed and watertight. Raw marching tetrahedra
// produces slivers wherever the surface passes close to a grid node; the relaxation moves each vertex to
// its neighbours' average within the tangent plane (normal from the numerical gradient of phi) and then
// projects it back with Newton steps x -= phi(x) grad phi / |grad phi|^2, which equalises edge lengths
// without moving the vertices off the surface (connectivity is unchanged, so the topology is kept). On a
// sphere of 10 cells radius the smallest angle goes from ~0 (raw) to ~20 degrees. Where the cell is close
// to the local radius of curvature, relaxation can leave a triangle folded over; callers that need it check
// the orientation against grad phi (synthetic_figure does, and refines its grid).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

namespace hskel {

// Implicit function: negative inside, positive outside, zero on the surface. It should be continuous and,
// when relaxation is used, differentiable near the surface (a signed distance is ideal).
using ImplicitFunction = std::function<double(const Eigen::Vector3d&)>;

// Regular grid of cubic cells: node (i, j, k) is at origin + cell * (i, j, k), 0 <= i < nodes.x(), ...
struct IsoGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // position of node (0, 0, 0)
  double cell = 0.0;                                 // edge length of the cubic cells, > 0
  Eigen::Vector3i nodes = Eigen::Vector3i::Zero();   // node counts along x, y, z, each >= 2
};

// The grid covering the box [lo, hi] padded by `padding_cells` cells on every side, its origin shifted
// down by `shift` cells (each component in [0, 1]; a random shift gives a different triangulation of the
// same surface). Throws InvalidInput when cell <= 0, the box is empty or not finite, or shift is outside
// [0, 1].
IsoGrid iso_grid_around(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell,
                        int padding_cells = 2, const Eigen::Vector3d& shift = Eigen::Vector3d::Zero());

struct MarchingTetrahedraOptions {
  int relax_iterations = 8;  // tangential smoothing + projection rounds; 0 returns the raw extraction
  int projection_steps = 3;  // Newton steps per projection onto phi = 0
  double zero_nudge = 1e-9;  // samples with |phi| < zero_nudge become +zero_nudge (no vertex on a node)
  double max_nodes = 6e7;    // refuse grids with more nodes than this (memory guard)

  bool is_valid(std::string* why) const;
};

struct IsoSurface {
  Eigen::MatrixX3d V;  // #V by 3 vertex positions (on phi = 0 after relaxation)
  Eigen::MatrixX3i F;  // #F by 3 triangles, counter-clockwise seen from the positive (outside) side
};

// Extracts the zero level set of `phi` sampled on `grid`. The result is a closed, oriented, manifold
// triangle mesh (possibly empty, possibly several components: the topology is that of the sampled
// interpolant) when phi > 0 on every boundary node of the grid; otherwise it is open where the surface
// leaves the grid. Throws InvalidInput when the grid or the options are invalid, the grid is too large, or
// phi returns a non-finite value at a node.
IsoSurface marching_tetrahedra(const ImplicitFunction& phi, const IsoGrid& grid,
                               const MarchingTetrahedraOptions& options = {});

}  // namespace hskel
