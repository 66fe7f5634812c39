// Shared fixtures of the rig tests: a closed tube along x with bones on its axis, meshes with extra shells, and a
// rig built once on the synthetic figure.
#pragma once

#include <vector>

#include "hskel/mesh/mesh.h"
#include "hskel/rig/bone_heat_weights.h"
#include "hskel/rig/build_rig.h"
#include "hskel/skeleton/extract_skeleton.h"

namespace hskel::test {

// A closed tube of radius r along x from 0 to length (capped by flat discs), `segments` around, `rings` along.
Mesh closed_tube(double radius, double length, int segments, int rings);

// `mesh` with `shells` small spheres (radius `shell_radius`) added at pseudo-random points inside its bounding box.
Mesh with_shells(const Mesh& mesh, int shells, double shell_radius);

// The mesh scaled by s about the origin.
Mesh scaled(const Mesh& mesh, double s);

// The synthetic figure's poses, its extraction (with its geometry kept) and its rig, built once per test process.
struct RiggedFigure {
  std::vector<Mesh> mesh;
  std::vector<const Mesh*> poses;
  ExtractResult skeleton;
  Rig rig;
};
const RiggedFigure& rigged_figure();

}  // namespace hskel::test
