// Discrete curvatures per vertex (SPEC stage 2 and 4).
//   mean_curvature:     H = 1/2 (M^-1 L x) . n, signed, positive on a convex surface with outward normals
//                       (H = 1/r on a sphere of radius r). On boundary vertices the cotangent Laplacian of the
//                       positions measures the border's own curvature, not the surface's, so H there is the
//                       average of H over the vertex's interior neighbours (0 if it has none).
//   gaussian_curvature: K = (2 pi - sum of corner angles) / A_v on interior vertices (angle defect over the
//                       barycentric area, K = 1/r^2 on a sphere); on boundary vertices (pi - sum) / A_v, the
//                       discrete geodesic curvature density of the border, so that sum K A_v = 2 pi chi
//                       (Gauss-Bonnet with boundary) holds exactly.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "hskel/mesh/mesh.h"

namespace hskel {

// #V signed mean curvature. L and the vertex areas may be passed to reuse them (empty = computed here).
Eigen::VectorXd mean_curvature(const Mesh& mesh, const Eigen::SparseMatrix<double>& L = {},
                               const Eigen::VectorXd& vertex_area = {});

// #V Gaussian curvature (angle defect divided by the vertex area; 0 where the area is 0).
Eigen::VectorXd gaussian_curvature(const Mesh& mesh, const Eigen::VectorXd& vertex_area = {});

// #V angle defect itself (integrated Gaussian curvature per vertex).
Eigen::VectorXd angle_defect(const Mesh& mesh);

}  // namespace hskel
