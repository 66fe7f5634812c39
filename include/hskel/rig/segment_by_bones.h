// Skeleton-driven segmentation (paper §4.3): every reference vertex is labelled by its strongest bone; with
// merge_chains, the bones of a chain through joints of one child (a leg's thigh and shin) are one part. The weights
// are pose-invariant, so is the segmentation; each pose takes it through the correspondence (carry_labels).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/io/write_mesh.h"
#include "hskel/mesh/mesh.h"
#include "hskel/rig/rig.h"

namespace hskel {

struct Segmentation {
  Eigen::VectorXi label;                 // per reference vertex, its part
  std::vector<std::string> names;        // per part: its bones' end joints, joined by '+'
  std::vector<std::vector<int>> bones;   // per part, its bones
};

// heat: label by the bone-heat weights instead of the fitted ones.
Segmentation segment_by_bones(const Rig& rig, bool merge_chains = false, bool heat = false);

// The labels on pose `pose`'s own vertices: each takes the label of the reference vertex whose corresponding point is
// nearest it. Throws InvalidInput for mismatched sizes.
Eigen::VectorXi carry_labels(const Eigen::VectorXi& labels, const SurfacePoints& correspondence, const Mesh& pose);

// A colour per label: hues a golden-ratio turn apart, so that neighbouring labels differ.
VertexColors label_colors(const Eigen::VectorXi& labels);

}  // namespace hskel
