#include "hskel/rig/segment_by_bones.h"

#include <nanoflann.hpp>

#include <cmath>

#include "hskel/core/error.h"

namespace hskel {

Segmentation segment_by_bones(const Rig& rig, bool merge_chains, bool heat) {
  const SkinWeights& w = heat ? rig.heat_weights : rig.weights;
  const RigSkeleton& s = rig.skeleton;
  const int B = static_cast<int>(rig.bone_joint.size());
  std::vector<int> part(B, -1);
  Segmentation out;
  const auto children = s.children();
  std::vector<int> bone_of(s.num_joints(), -1);  // the bone ending at each joint
  for (int b = 0; b < B; ++b) bone_of[rig.bone_joint[b]] = b;
  for (int j : rig.bfs_order) {
    const int b = bone_of[j];
    if (b < 0) continue;
    const int p = s.parent[j];
    // A bone continues its parent bone's part when the joint between them has only this child.
    if (merge_chains && bone_of[p] >= 0 && children[p].size() == 1) {
      part[b] = part[bone_of[p]];
    } else {
      part[b] = static_cast<int>(out.names.size());
      out.names.emplace_back();
      out.bones.emplace_back();
    }
    out.bones[part[b]].push_back(b);
    out.names[part[b]] += (out.names[part[b]].empty() ? "" : "+") + s.names[j];
  }
  out.label.resize(w.num_vertices());
  for (int v = 0; v < w.num_vertices(); ++v) out.label[v] = w.influence(v, 0) >= 0 ? part[w.influence(v, 0)] : 0;
  return out;
}

Eigen::VectorXi carry_labels(const Eigen::VectorXi& labels, const SurfacePoints& c, const Mesh& pose) {
  if (labels.size() != c.position.rows()) throw InvalidInput("carry_labels: one label per corresponding point is needed");
  using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixX3d, 3>;
  const Eigen::MatrixX3d points = c.position;
  Tree tree(3, std::cref(points), 16);
  tree.index->buildIndex();
  Eigen::VectorXi out(pose.num_vertices());
  for (int v = 0; v < pose.num_vertices(); ++v) {
    const Eigen::Vector3d x = pose.V().row(v).transpose();
    Eigen::Index idx = 0;
    double d2 = 0.0;
    tree.query(x.data(), 1, &idx, &d2);
    out[v] = labels[idx];
  }
  return out;
}

VertexColors label_colors(const Eigen::VectorXi& labels) {
  VertexColors out(labels.size(), 3);
  for (Eigen::Index v = 0; v < labels.size(); ++v) {
    // Hues a golden-ratio turn apart, full saturation, alternating value.
    const int l = std::max(0, labels[v]);
    const double h = std::fmod(0.11 + 0.618034 * l, 1.0) * 6.0, value = l % 2 ? 0.75 : 1.0;
    const int i = static_cast<int>(h);
    const double f = h - i, q = value * (1.0 - f), t = value * f;
    double r = 0, g = 0, b = 0;
    switch (i % 6) {
      case 0: r = value, g = t; break;
      case 1: r = q, g = value; break;
      case 2: g = value, b = t; break;
      case 3: g = q, b = value; break;
      case 4: r = t, b = value; break;
      default: r = value, b = q; break;
    }
    out.row(v) << static_cast<unsigned char>(255 * r), static_cast<unsigned char>(255 * g),
        static_cast<unsigned char>(255 * b);
  }
  return out;
}

}  // namespace hskel
