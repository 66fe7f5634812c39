// Points spread evenly by arc length along an isocurve, so that a mean over them is the curve's line integral
// divided by its length, however the triangulation happened to cut the curve (an isocurve's own points are its
// crossings of mesh edges: crowded where the triangles are small).
#pragma once

#include <Eigen/Core>

#include "hskel/reeb/level_sets.h"

namespace hskel {

// n points (n >= 1) at equal arc-length steps along `curve`: a loop at (i + 0.5) / n of its length from its
// point farthest from its centre, an open polyline at i / (n - 1) from end to end (its midpoint when n = 1). A curve of one point
// gives that point n times; of no point, an empty matrix. Throws InvalidInput when n < 1.
Eigen::MatrixX3d resample_isocurve(const Isocurve& curve, int n);

}  // namespace hskel
