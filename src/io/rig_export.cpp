#include "hskel/io/rig_export.h"

#include <cctype>
#include <set>

#include "hskel/core/error.h"
#include "hskel/rig/bone_transforms.h"
#include "hskel/rig/reroot_skeleton.h"

namespace hskel {

std::vector<int> bone_of_joint(const Rig& rig) {
  const int J = rig.skeleton.num_joints();
  std::vector<int> of(J, -1);
  for (size_t b = 0; b < rig.bone_joint.size(); ++b) {
    const int c = rig.bone_joint[b];
    if (c < 0 || c >= J || rig.skeleton.parent[c] < 0 || of[c] >= 0)
      throw InvalidInput("rig: bone " + std::to_string(b) + " does not end at a non-root joint of its own");
    of[c] = static_cast<int>(b);
  }
  for (int j = 0; j < J; ++j)
    if (rig.skeleton.parent[j] >= 0 && of[j] < 0)
      throw InvalidInput("rig: no bone ends at joint " + std::to_string(j) + " (" + rig.skeleton.names[j] +
                         ")");
  return of;
}

void check_exportable_rig(const Rig& rig, const Mesh* reference) {
  const RigSkeleton& s = rig.skeleton;
  const int J = s.num_joints(), N = s.num_poses();
  if (J == 0 || N == 0) throw InvalidInput("rig: no joint or no pose");
  if (static_cast<int>(s.names.size()) != J) throw InvalidInput("rig: one name per joint is needed");
  if (static_cast<int>(rig.transforms.size()) != N)
    throw InvalidInput("rig: " + std::to_string(rig.transforms.size()) + " poses of transforms for " +
                       std::to_string(N) + " poses of joints");
  for (const auto& P : s.joints)
    if (P.rows() != J || !P.allFinite())
      throw InvalidInput("rig: a pose's joints are not " + std::to_string(J) + " finite points");
  if (rig.reference < 0 || rig.reference >= N) throw InvalidInput("rig: the reference pose is out of range");
  if (rig.root < 0 || rig.root >= J || s.parent[rig.root] != -1)
    throw InvalidInput("rig: the root is not the root joint");
  if (static_cast<int>(breadth_first_order(s).size()) != J)
    throw InvalidInput("rig: the joints' parents do not form one tree");
  const std::vector<int> of = bone_of_joint(rig);
  for (const auto& T : rig.transforms) {
    if (T.size() != rig.bone_joint.size()) throw InvalidInput("rig: a pose has not one transform per bone");
    for (const auto& t : T)
      if (!t.R.allFinite() || !t.t.allFinite()) throw InvalidInput("rig: a bone transform is not finite");
  }
  if (!reference) return;
  const int B = static_cast<int>(rig.bone_joint.size());
  for (const SkinWeights* w : {&rig.weights, &rig.heat_weights}) {
    if (w->num_vertices() != reference->num_vertices() || w->weight.rows() != w->influence.rows())
      throw InvalidInput("rig: " + std::to_string(w->num_vertices()) +
                         " rows of weights for a reference mesh of " +
                         std::to_string(reference->num_vertices()) + " vertices");
    for (int v = 0; v < w->num_vertices(); ++v) {
      double sum = 0.0;
      for (int c = 0; c < SkinWeights::kMaxInfluences; ++c) {
        const int b = w->influence(v, c);
        const double x = w->weight(v, c);
        if (b >= B || (b < 0 && x != 0.0) || !(x >= 0.0))
          throw InvalidInput("rig: vertex " + std::to_string(v) +
                             " has a weight on no bone or a negative weight");
        if (b >= 0) sum += x;
      }
      if (!(sum > 0.0)) throw InvalidInput("rig: vertex " + std::to_string(v) + " has no weight");
    }
  }
}

Rig reroot_rig(const Rig& rig, int root) {
  bone_of_joint(rig);  // checks that every non-root joint ends one bone
  Rig out = rig;
  out.skeleton = reroot_skeleton(rig.skeleton, root);
  out.root = root;
  for (size_t b = 0; b < rig.bone_joint.size(); ++b) {
    const int c = rig.bone_joint[b], p = rig.skeleton.parent[c];
    // The segment {p, c}: its child joint in the new hierarchy is the one whose parent is the other.
    if (out.skeleton.parent[c] == p)
      out.bone_joint[b] = c;
    else if (out.skeleton.parent[p] == c)
      out.bone_joint[b] = p;
    else
      throw InvalidInput("reroot_rig: bone " + std::to_string(b) + " does not join a joint to its parent");
  }
  out.bfs_order = breadth_first_order(out.skeleton);
  out.pose_parameters = pose_parameters(out.skeleton, out.bone_joint, out.transforms, out.reference);
  return out;
}

std::vector<RigidTransform> joint_frames(const Rig& rig, int pose) {
  if (pose < 0 || pose >= rig.skeleton.num_poses() || pose >= static_cast<int>(rig.transforms.size()))
    throw InvalidInput("joint_frames: no pose " + std::to_string(pose));
  const std::vector<int> of = bone_of_joint(rig);
  const Eigen::MatrixX3d& J0 = rig.skeleton.joints[rig.reference];
  std::vector<RigidTransform> out(of.size());
  for (size_t c = 0; c < of.size(); ++c) {
    if (of[c] < 0) {
      out[c].t = rig.skeleton.joints[pose].row(c).transpose();
      continue;
    }
    const RigidTransform& T = rig.transforms[pose][of[c]];
    out[c].R = T.R;
    out[c].t = T.apply(J0.row(c).transpose());
  }
  return out;
}

std::vector<std::string> token_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (size_t i = 0; i < names.size(); ++i) {
    std::string t;
    bool run = false;
    for (unsigned char ch : names[i]) {
      const bool ok = std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.';
      if (ok)
        t += static_cast<char>(ch), run = false;
      else if (!run)
        t += '_', run = true;
    }
    if (t.empty()) t = "joint";
    if (seen.count(t)) t += "_" + std::to_string(i);
    seen.insert(t);
    out.push_back(t);
  }
  return out;
}

}  // namespace hskel
