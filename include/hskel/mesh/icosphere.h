// Icosphere: the icosahedron with `subdivisions` 1-to-4 splits, vertices on the sphere (20 * 4^s faces). An
// analytic test and benchmark shape with known curvature (1/r) and area (-> 4 pi r^2).
#pragma once

#include "hskel/mesh/mesh.h"

namespace hskel {

Mesh icosphere(int subdivisions, double radius = 1.0);

}  // namespace hskel
