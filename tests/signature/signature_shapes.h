// Shapes without a natural source point for the signature tests, generated in code: implicit surfaces meshed
// by marching tetrahedra (synth/marching_tetrahedra.h), so that one surface meshed on two grids (another cell
// size, a shifted origin) gives two triangulations of it without CGAL.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/mesh/mesh.h"

namespace hskel::test {

// Names of the shapes below: "cup", "vase", "chair", "torus".
std::vector<std::string> shape_names();

// One of them, about 1 high, meshed with cells of `cell` (grid origin shifted by `shift` cells, each in [0,
// 1]):
//   cup    a cylindrical cup of revolution: a wall 0.1 thick, a bottom, open at the top (a genus-0 closed
//   surface) vase   a solid of revolution with a bulging belly and a narrow neck chair  a union of boxes: a
//   seat, four legs and a back torus  major radius 0.4, minor radius 0.15
// Throws std::invalid_argument for an unknown name.
Mesh implicit_shape(const std::string& name, double cell = 0.03,
                    const Eigen::Vector3d& shift = Eigen::Vector3d::Zero());

// `mesh` rotated by `degrees` about `axis`, scaled by `scale`, its vertices renumbered by a fixed
// pseudo-random permutation (`permutation` receives, for each old vertex, its new index) and its faces
// shuffled and their corners rotated.
Mesh moved_and_relabelled(const Mesh& mesh, double degrees, const Eigen::Vector3d& axis, double scale,
                          std::vector<int>* permutation = nullptr, unsigned seed = 7);

}  // namespace hskel::test
