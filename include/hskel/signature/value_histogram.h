// Area-weighted histogram of a per-vertex field, the form of the conformal-factor signature of Ben-Chen &
// Gotsman (paper §4.4's baseline): bin k holds the fraction of the surface area where the field, linear over
// each triangle, lies in [lo + k w, lo + (k + 1) w), w = (hi - lo) / bins; the area below lo counts in the
// first bin and the area above hi in the last, so the bins sum to 1. The areas come from sublevel_areas (the
// triangles cut exactly along the bin edges), not from vertex areas, so that two triangulations of one
// surface give the same histogram up to their discretisation error rather than up to a ring of vertices.
#pragma once

#include <Eigen/Core>

#include "hskel/mesh/mesh.h"

namespace hskel {

// #bins fractions of the area of the faces where the field is finite (faces with a NaN corner are left out).
// Throws InvalidInput for bins < 1, !(lo < hi), a field of the wrong size, or a field with no finite face.
Eigen::VectorXd value_histogram(const Mesh& mesh, const Eigen::VectorXd& field, double lo, double hi,
                                int bins);

}  // namespace hskel
