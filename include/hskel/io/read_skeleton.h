// skeleton.json read back (schema in docs/skeleton-json.md): the result of `hskel extract`
// (write_skeleton_json) or a peer's graph skeleton of one mesh (write_graph_skeleton_json), as typed data.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hskel/skeleton/extract_options.h"
#include "hskel/skeleton/extract_skeleton.h"
#include "hskel/skeleton/map_source.h"

namespace hskel {

struct SkeletonFile {
  std::string path;                // the file read
  int version = 1;                 // the format version (1)
  std::vector<std::string> poses;  // the pose files, in order: N >= 1
  int reference = 0;               // index of the reference pose
  std::string peer;                // the method of a peer's graph (e.g. "cgal-mcf"); empty for hskel's result
  // #J joints: name, parent (-1 for a root: one per connected component of a peer's graph), kind, branch,
  // isovalue. A peer's graph has no kind, branch or isovalue: they read as JointKind::joint, -1 and 0.
  std::vector<ExtractedJoint> joints;
  std::vector<Eigen::MatrixX3d> positions;          // per pose, #J by 3
  std::vector<Eigen::MatrixX3d> initial_positions;  // per pose, #J by 3, before refinement; empty when absent
  // Per joint, the length of the bone to its parent (0 for a root); empty when the file has no bones.
  Eigen::VectorXd bone_length;
  struct PoseSource {
    int vertex = -1;
    SourceMethod method = SourceMethod::given;
    double descriptor_error = 0.0;
  };
  std::vector<PoseSource> sources;  // per pose; empty when the file has none (a peer's graph)
  std::string source_choice;        // why the source was chosen, when it was chosen automatically
  // Seconds by stage, in the file's (alphabetical) order.
  std::vector<std::pair<std::string, double>> timings;
  // The options of the run; empty when the file has none, or has them in the ungrouped layout of files
  // written before the options object was grouped as ExtractOptions is (recognised by its "levels" field).
  std::optional<ExtractOptions> options;
};

// Reads a skeleton.json; `path_or_dir` is the file or a directory holding one. The fields `boundary`,
// `branches`, `pose_reports` and `solver` are not read. Throws IoError naming the file, and the field where
// there is one, when the file cannot be read or is not JSON, its format is not "hskel-skeleton" or its
// version not 1, a field is missing (`poses`, `joints` and each joint's `name`, `parent` and `positions` are
// required; the rest may be absent) or of the wrong type, a name (joint kind, source method, option enum) is
// unknown, or the sizes disagree: a joint without one position per pose, a parent out of range or a cycle of
// parents, a reference out of range, a bone whose parent is not its child's, sources not one per pose.
SkeletonFile read_skeleton_json(const std::string& path_or_dir);

}  // namespace hskel
