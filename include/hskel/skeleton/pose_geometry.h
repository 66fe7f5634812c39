// Per-pose operators and solvers, built once and shared by every stage of skeleton extraction
// (STYLE.md "Factor once"): cotan Laplacian, mass, curvatures, and the heat-geodesic solver.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "hskel/geometry/heat_geodesic.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

struct PoseGeometry {
  const Mesh* mesh = nullptr;  // not owned; must outlive this object
  MeshOperators ops;
  std::unique_ptr<HeatGeodesicSolver> geodesic;
  Eigen::VectorXd face_area;   // per triangle
  double area = 0.0;           // total area of the main component
  int component = 0;           // the component the analysis runs on (the largest)
};

PoseGeometry pose_geometry(const Mesh& mesh, const HeatGeodesicOptions& options = {});

// True when a and b have the same vertex count and identical face lists (so vertex i is the same material
// point in both, the fast path of SPEC stage 1).
bool same_connectivity(const Mesh& a, const Mesh& b);

// Area-weighted quantiles (at (i + 0.5) / n, i < n) of a distance field over the main component, divided by
// sqrt(area): an isometry- and triangulation-invariant description of where the field's source sits.
Eigen::VectorXd distance_quantiles(const PoseGeometry& g, const Eigen::VectorXd& distance, int n);

}  // namespace hskel
