#include "validate_extraction.h"

#include <string>

#include "hskel/core/error.h"
#include "pipeline.h"

namespace hskel {

int validate_extraction(const std::vector<const Mesh*>& poses, int source_vertex,
                        const ExtractOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("extract options: " + why);
  const int N = static_cast<int>(poses.size());
  if (N < 2) throw InvalidInput("skeleton extraction needs at least 2 poses, got " + std::to_string(N));
  const int R = options.reference;
  if (R >= N)
    throw InvalidInput("reference pose " + std::to_string(R) + " does not exist (" + std::to_string(N) +
                       " poses)");
  for (int k = 0; k < N; ++k)
    if (!poses[k]) throw InvalidInput(pose_name(k) + " is null");
  const int nv = poses[R]->num_vertices();
  if (source_vertex < -1 || source_vertex >= nv)
    throw InvalidInput("source vertex " + std::to_string(source_vertex) +
                       " is out of range for the reference (" + std::to_string(nv) +
                       " vertices; -1 chooses one automatically)");
  const std::vector<int>& given = options.source.pose_sources;
  if (given.empty()) return source_vertex;
  if (static_cast<int>(given.size()) != N)
    throw InvalidInput("pose_sources needs one entry per pose (" + std::to_string(N) + "), got " +
                       std::to_string(given.size()));
  for (int k = 0; k < N; ++k)
    if (given[k] < -1 || given[k] >= poses[k]->num_vertices())
      throw InvalidInput(pose_name(k) + ": explicit source vertex " + std::to_string(given[k]) +
                         " is out of range");
  if (given[R] < 0) return source_vertex;
  if (source_vertex >= 0 && source_vertex != given[R])
    throw InvalidInput("the reference pose's source is given twice: vertex " + std::to_string(source_vertex) +
                       " and, in pose_sources, vertex " + std::to_string(given[R]));
  return given[R];
}

}  // namespace hskel
