// Occlusion queries against a triangle mesh through Embree (libembree-dev, Apache-2.0): is the open segment between
// two points free of the surface? Used for the visibility of bones from the surface in bone-heat skinning
// (Baran & Popović 2007). The scene is built once; queries may run concurrently.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "hskel/mesh/mesh.h"

namespace hskel {

class RayCaster {
 public:
  // Keeps a copy of the mesh's vertices and faces (single precision, as Embree stores them). Throws SolverFailure
  // when Embree cannot build the scene.
  explicit RayCaster(const Mesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // True when the segment from `from` to `to`, shortened by `margin` (a length) at both ends, crosses no triangle.
  // A segment shorter than 2 x margin is free.
  bool segment_free(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double margin) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hskel
