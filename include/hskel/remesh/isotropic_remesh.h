// Isotropic remeshing (CGAL::Polygon_mesh_processing::isotropic_remeshing), so that tests and benchmarks can
// give every pose its own triangulation, as the paper does (issue 2, item 5).
// This header belongs to the optional GPL target `hskel_cgal` (CMake option HSKEL_WITH_CGAL); it is usable
// only when HSKEL_HAVE_CGAL is defined.
#pragma once

#include <string>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

struct IsotropicRemeshOptions {
  // Target edge length in the mesh's units; if <= 0, relative_edge_length x bbox diagonal is used.
  double target_edge_length = 0.0;
  double relative_edge_length = 0.01;
  // Split/collapse/flip/smooth/project rounds.
  int iterations = 3;
  // Keep boundary edges (holes) where they are: they are only split, never moved or collapsed.
  bool protect_boundaries = true;
  // Close every hole first (CGAL's triangulate_refine_and_fair_hole: a patch refined to the border's density and
  // faired), so that the result is a closed surface, as a watertight benchmark wants; protect_boundaries then has
  // nothing left to protect.
  bool fill_holes = false;

  bool is_valid(std::string* why) const;
};

// A new triangulation of the same surface (vertices stay on the input surface). Throws InvalidInput for
// invalid options or a mesh CGAL cannot remesh (non-manifold), SolverFailure if CGAL fails.
Mesh isotropic_remesh(const Mesh& mesh, const IsotropicRemeshOptions& options = {},
                      const Reporter& reporter = silent_reporter());

}  // namespace hskel
