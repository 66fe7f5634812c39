#include "map_pose_sources.h"

#include "hskel/core/parallel_for.h"

namespace hskel {
namespace {

// The reference's source: as given, or chosen on its surface.
int reference_source_of(const PipelinePoses& p, int given, const MapSourceOptions& options,
                        std::string* choice, const Reporter& reporter) {
  if (given >= 0) return given;
  const AutoSource a = choose_source(p.geo[p.R], options);
  *choice = a.reason;
  reporter.info("no source given: chose vertex " + std::to_string(a.vertex) + ": " + a.reason);
  return a.vertex;
}

}  // namespace

PoseSources map_pose_sources(const PipelinePoses& p, int reference_source, const ExtractOptions& options,
                             const Reporter& reporter) {
  std::string choice;
  const int source = reference_source_of(p, reference_source, options.source.map, &choice, reporter);
  if (p.reference().vertex_component()[source] != p.geo[p.R].component)
    reporter.warn("the source vertex is not on the reference's largest component");
  PoseSources out{source, choice, std::vector<PoseSource>(p.N),
                  SourceMapper(p.geo[p.R], source, options.source.map)};
  const std::vector<int>& given = options.source.pose_sources;
  parallel_for(p.N, options.threads, [&](int k) {
    PoseSource& ps = out.pose[k];
    if (k != p.R && !given.empty() && given[k] >= 0) {
      ps = {given[k], SourceMethod::given, 0.0};
    } else if (k == p.R) {
      ps = {source, choice.empty() ? SourceMethod::given : SourceMethod::automatic, 0.0};
    } else {
      const SourceMatch m = out.mapper.map(p.geo[k]);
      ps = {m.vertex, m.method, m.descriptor_error};
    }
  });
  return out;
}

}  // namespace hskel
