// What every stage of the skeleton extraction reads (extract_skeleton.cpp, docs/pipeline.md): the poses and
// their operators, built once. Private to the pipeline; its stages' headers sit beside this one in
// src/skeleton/.
#pragma once

#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"
#include "hskel/skeleton/extract_options.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

struct PipelinePoses {
  std::vector<const Mesh*> mesh;  // not owned
  int N = 0;                      // number of poses
  int R = 0;                      // the reference pose
  std::vector<PoseGeometry> geo;  // per pose: operators, factorisations, geodesic solver
  std::vector<bool>
      shares_connectivity;  // per pose: same connectivity as the reference (never the reference)
  double unit = 1.0;        // sqrt(area) of the reference: the unit of every relative length

  const Mesh& reference() const { return *mesh[R]; }
};

// Builds every pose's operators (on up to `threads` threads) and checks which share the reference's
// connectivity.
PipelinePoses pipeline_poses(const std::vector<const Mesh*>& poses, const ExtractOptions& options);

// "pose k", as messages name a pose.
std::string pose_name(int k);

}  // namespace hskel
