#include "pipeline.h"

#include <cmath>

#include "hskel/core/parallel_for.h"

namespace hskel {

PipelinePoses pipeline_poses(const std::vector<const Mesh*>& poses, const ExtractOptions& options) {
  PipelinePoses p;
  p.mesh = poses;
  p.N = static_cast<int>(poses.size());
  p.R = options.reference;
  p.geo.resize(p.N);
  p.shares_connectivity.assign(p.N, false);
  for (int k = 0; k < p.N; ++k)
    p.shares_connectivity[k] = k != p.R && same_connectivity(*poses[p.R], *poses[k]);
  parallel_for(p.N, options.threads,
               [&](int k) { p.geo[k] = pose_geometry(*poses[k], options.constraints.harmonic.geodesic); });
  p.unit = std::sqrt(p.geo[p.R].area);
  return p;
}

std::string pose_name(int k) { return "pose " + std::to_string(k); }

}  // namespace hskel
