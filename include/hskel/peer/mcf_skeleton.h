// The static-mesh peer for the benchmark (issue 4, item 4): CGAL's mean-curvature-flow skeleton
// (CGAL::extract_mean_curvature_flow_skeleton, Tagliasacchi et al. 2012) of one pose. Part of the optional
// GPL target `hskel_cgal`; usable only when HSKEL_HAVE_CGAL is defined.
#pragma once

#include "hskel/eval/skeleton_metrics.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

// The curve skeleton of the largest component of `mesh`, its holes filled first (CGAL needs a closed
// surface), as a graph: its nodes are Skeleton::joints, its edges Skeleton::bones. Throws InvalidInput when
// the component is non-manifold or a hole cannot be filled, SolverFailure when CGAL fails.
Skeleton mcf_skeleton(const Mesh& mesh);

}  // namespace hskel
