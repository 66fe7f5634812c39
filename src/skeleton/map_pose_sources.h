// Stage 1 of the extraction: the source point on every pose (paper §3.2, SPEC stage 1). The reference's
// source is given, or chosen automatically (choose_source, map_source.h); a pose's own entry of pose_sources
// is taken as it is; a pose with the reference's connectivity takes its vertex index; every other pose has it
// mapped by descriptor.
#pragma once

#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/skeleton/map_source.h"
#include "pipeline.h"

namespace hskel {

struct PoseSource {
  int vertex = -1;
  SourceMethod method = SourceMethod::given;
  double error = 0.0;  // relative descriptor error of a mapped source
};

struct PoseSources {
  int reference_source = -1;
  std::string choice;            // why the reference's source was chosen, when it was chosen automatically
  std::vector<PoseSource> pose;  // per pose
  SourceMapper mapper;           // the reference's side of the mapping, for the stages that map again
};

// reference_source: given on the reference, or -1 to choose one (said as an info line). Throws InvalidInput
// when a pose has no protrusion tip to map from.
PoseSources map_pose_sources(const PipelinePoses& poses, int reference_source, const ExtractOptions& options,
                             const Reporter& reporter);

}  // namespace hskel
