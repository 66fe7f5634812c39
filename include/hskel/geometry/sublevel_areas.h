// Area of a sublevel set {x : u(x) <= level} of a per-vertex field u, taken as linear over each triangle:
// whole triangles below the level, cut ones clipped exactly along the level line. Summing the areas of the
// vertices with u <= level instead quantises the answer at the edge length, so that two triangulations of one
// surface disagree by a ring of vertex areas (on two remeshings of a cow's nose, enough to change which point
// looks most like the nose: map_source.cpp; measured: docs/tuning-log.md).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/mesh/mesh.h"

namespace hskel {

// Per level, the area of the faces' part where the linear interpolant of `field` is at most that level.
// face_area: the mesh's triangle areas (face_areas in hskel/geometry/mass_matrix.h). A vertex whose value is +inf
// (a geodesic distance on another component) is above every level. Throws InvalidInput for mismatched sizes, a
// NaN or -inf value, or a NaN level.
std::vector<double> sublevel_areas(const Mesh& mesh, const Eigen::VectorXd& face_area, const Eigen::VectorXd& field,
                                   const std::vector<double>& levels);

}  // namespace hskel
