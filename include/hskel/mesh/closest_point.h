// Closest points on a triangle mesh, for sampling a per-vertex field of one triangulation at the points of
// another (remeshing invariance tests, snapping a 3-D source point to the surface, evaluation).
// Queries use a kd-tree over the vertices (nanoflann): the triangles around the k nearest vertices are
// searched, which is exact for query points on or near the surface (closer than the local edge length)
// and a good approximation farther away. Also the closest-point primitives: on a triangle, on a segment.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "hskel/mesh/mesh.h"

namespace hskel {

struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();  // weights of F(face, 0..2)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double distance = 0.0;
};

class ClosestPointQuery {
 public:
  // Keeps a reference to `mesh`, which must outlive the query object.
  explicit ClosestPointQuery(const Mesh& mesh, int nearest_vertices = 8);
  ~ClosestPointQuery();

  SurfacePoint closest(const Eigen::Vector3d& p) const;
  int nearest_vertex(const Eigen::Vector3d& p) const;

  // Value of a per-vertex field at a surface point (barycentric interpolation).
  double interpolate(const Eigen::VectorXd& field, const SurfacePoint& s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const Mesh* mesh_;
  int k_;
};

// Distance from p to the segment [a, b] (to a when the segment is a point).
double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Closest point of triangle (a, b, c) to p; returns the barycentric coordinates.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

}  // namespace hskel
