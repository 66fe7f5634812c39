// Lumped mass (SPEC "Notation"): the mixed Voronoi area of each vertex (Meyer et al. 2003), whose entries
// sum to the surface area exactly.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "hskel/mesh/mesh.h"

namespace hskel {

// #V vertex areas (0 for unreferenced vertices).
Eigen::VectorXd vertex_areas(const Mesh& mesh);

// #V by #V diagonal sparse matrix with vertex_areas() on its diagonal.
Eigen::SparseMatrix<double> mass_matrix(const Mesh& mesh);

// #F triangle areas.
Eigen::VectorXd face_areas(const Mesh& mesh);

}  // namespace hskel
