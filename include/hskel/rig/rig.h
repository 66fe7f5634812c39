// From skeleton to rig (issue 35): a skeleton with equal bone lengths in every pose, plus what animates a mesh with it
// by linear blend skinning (LBS): per pose a rigid transform of every joint that carries bones, the paper's §4.2 pose
// parameters, skinning weights on the reference mesh, and for every reference vertex its corresponding point on
// every pose. build_rig (build_rig.h) makes one from an extraction; the types are here.
//
// A rig's influences are its bones: bone b, from joint parent(c) to joint c (its child joint, `bone_joint[b]`), has one
// rigid transform per pose, and the skin weighs bones. A joint with several children (a pelvis) thus lets each of its
// bones turn on its own, as the examples' skin does. In a joint hierarchy (glTF, BVH) joint c's node carries the
// rotation of the bone that ends at c. The hierarchy is rooted at the body's central junction (a pelvis or a chest) by
// default, not at the harmonic field's source (rig_root in reroot_skeleton.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace hskel {

// A skeleton in every pose: joint names, a parent per joint (-1 for the single root), positions per pose.
struct RigSkeleton {
  std::vector<std::string> names;
  std::vector<int> parent;
  std::vector<Eigen::MatrixX3d> joints;  // per pose, #J by 3

  int num_joints() const { return static_cast<int>(parent.size()); }
  int num_poses() const { return static_cast<int>(joints.size()); }
  // Children of every joint, in index order.
  std::vector<std::vector<int>> children() const;
};

struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return R * x + t; }
};

// Sparse skinning weights: up to kMaxInfluences influences per vertex, sorted by weight (largest first), padded with
// influence -1 and weight 0; every row's weights are >= 0 and sum to 1.
struct SkinWeights {
  static constexpr int kMaxInfluences = 4;
  Eigen::Matrix<int, Eigen::Dynamic, kMaxInfluences> influence;
  Eigen::Matrix<double, Eigen::Dynamic, kMaxInfluences> weight;

  int num_vertices() const { return static_cast<int>(influence.rows()); }
};

// A point on a pose's surface: a face and barycentric coordinates of its corners, and the position they give.
struct SurfacePoints {
  Eigen::VectorXi face;            // #V
  Eigen::MatrixX3d barycentric;    // #V by 3
  Eigen::MatrixX3d position;       // #V by 3
};

// The paper's §4.2 pose parameters of one joint in one pose: the rotation from the reference of the bone that ends at
// the joint (the root's: none), in its parent joint's frame, breadth-first from the root; and how far the parent's
// rotation alone misses the joint's position (what a BVH's fixed offsets lose: 0 but below a junction, whose bones
// turn on their own).
struct JointPose {
  Eigen::Quaterniond local_rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d euler_xyz_degrees = Eigen::Vector3d::Zero();  // intrinsic x, then y, then z
  double offset_residual = 0.0;  // |pose offset - parent's rotation x reference offset| / bone length
};

struct Rig {
  RigSkeleton skeleton;                                  // re-rooted; joint indices as in the extraction
  int root = 0;                                          // the root joint
  std::vector<int> bone_joint;                           // per bone (influence), its child joint
  std::vector<std::vector<RigidTransform>> transforms;   // [pose][bone], from the reference pose
  std::vector<std::vector<JointPose>> pose_parameters;   // [pose][joint], breadth-first order in `bfs_order`
  std::vector<int> bfs_order;                            // the joints breadth-first from the root
  SkinWeights heat_weights;                              // bone heat (bone_heat_weights.h)
  SkinWeights weights;                                   // fitted to the examples (fit_skin_weights.h)
  std::vector<SurfacePoints> correspondence;             // per pose, every reference vertex's point there
  std::vector<bool> identical_connectivity;              // per pose: the correspondence is the identity
  int reference = 0;                                     // the reference pose
};

}  // namespace hskel
