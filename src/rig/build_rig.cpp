#include "hskel/rig/build_rig.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <string>

#include "hskel/core/error.h"
#include "hskel/core/parallel_for.h"
#include "hskel/geometry/vertex_normals.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/rig/bone_transforms.h"
#include "hskel/rig/linear_blend_skinning.h"
#include "hskel/rig/pose_correspondence.h"
#include "hskel/rig/reroot_skeleton.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {
namespace {

using Clock = std::chrono::steady_clock;

// "rig: <what> in <seconds> s" as a debug line, from t0 on; t0 moves to now.
void lap(const Reporter& reporter, const char* what, Clock::time_point& t0) {
  const auto now = Clock::now();
  reporter.debug(std::string("rig: ") + what + " in " + std::to_string(std::chrono::duration<double>(now - t0).count()) + " s");
  t0 = now;
}

// A vertex counts towards an influence's twist where its weight there is at least this.
constexpr double kTwistWeight = 0.1;

// The intrinsic fields of one pose, read at its own vertices: f, then the geodesic distance from the source and from
// every extremity over sqrt(area). NaN off the source's component is 0 here, far from every value on it.
Eigen::MatrixXd intrinsic_fields(const ExtractResult& x, const PoseGeometry& g, int k) {
  const PoseReport& pr = x.poses[k];
  std::vector<int> landmarks{pr.source_vertex};
  landmarks.insert(landmarks.end(), pr.extremity_vertices.begin(), pr.extremity_vertices.end());
  const int n = g.mesh->num_vertices();
  Eigen::MatrixXd out(n, 1 + static_cast<Eigen::Index>(landmarks.size()));
  out.col(0) = x.f[k];
  const double unit = std::sqrt(g.area);
  for (size_t l = 0; l < landmarks.size(); ++l) out.col(1 + l) = g.geodesic->distance({landmarks[l]}) / unit;
  return out.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
}

// Per reference vertex and field, the residual's scale: 1 / f_scale for f, 1 / (distance + near) for a distance.
Eigen::MatrixXd field_scales(const Eigen::MatrixXd& D, const RigOptions& o) {
  Eigen::MatrixXd S(D.rows(), D.cols());
  S.col(0).setConstant(1.0 / o.correspondence_f_scale);
  for (Eigen::Index l = 1; l < D.cols(); ++l) S.col(l) = (D.col(l).array() + o.correspondence_near).inverse().matrix();
  return S;
}

// Neighbouring bones: those that share a joint.
std::vector<std::vector<int>> bone_adjacency(const RigSkeleton& s, const std::vector<int>& bones) {
  std::vector<std::vector<int>> at(s.num_joints());  // the bones touching each joint
  for (size_t b = 0; b < bones.size(); ++b)
    at[bones[b]].push_back(static_cast<int>(b)), at[s.parent[bones[b]]].push_back(static_cast<int>(b));
  std::vector<std::vector<int>> adj(bones.size());
  for (const auto& touching : at)
    for (int a : touching)
      for (int b : touching)
        if (a != b && std::find(adj[a].begin(), adj[a].end(), b) == adj[a].end()) adj[a].push_back(b);
  return adj;
}

// The points of each influence for its transform in pose k: every vertex it weighs at least kTwistWeight, its target
// what the pose's point minus the other influences' share leaves to this influence (all of it on the first fit, when
// `others` is null), weighted by the weight squared.
std::vector<InfluencePoints> twist_points(const Eigen::MatrixX3d& V, const SkinWeights& w, const Eigen::MatrixX3d& Y,
                                          int num_influences, const std::vector<RigidTransform>* others) {
  std::vector<std::vector<Eigen::Index>> members(num_influences);
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c)
      if (w.influence(v, c) >= 0 && w.weight(v, c) >= kTwistWeight) members[w.influence(v, c)].push_back(v);
  std::vector<InfluencePoints> out(num_influences);
  for (int i = 0; i < num_influences; ++i) {
    InfluencePoints& p = out[i];
    const Eigen::Index m = static_cast<Eigen::Index>(members[i].size());
    p.reference.resize(m, 3), p.target.resize(m, 3), p.weight.resize(m);
    for (Eigen::Index r = 0; r < m; ++r) {
      const Eigen::Index v = members[i][r];
      const Eigen::Vector3d x = V.row(v).transpose();
      double wi = 0.0;
      Eigen::Vector3d rest = Y.row(v).transpose();
      for (int c = 0; c < SkinWeights::kMaxInfluences; ++c) {
        const int j = w.influence(v, c);
        if (j < 0) continue;
        if (j == i) wi = w.weight(v, c);
        else if (others) rest -= w.weight(v, c) * (*others)[j].apply(x);
      }
      p.reference.row(r) = x.transpose();
      p.target.row(r) = (others ? Eigen::Vector3d(rest / wi) : Eigen::Vector3d(Y.row(v).transpose())).transpose();
      p.weight[r] = others ? wi * wi : wi;
    }
  }
  return out;
}

// Everything the fitting loop works on.
struct Fit {
  const RigSkeleton* skeleton = nullptr;
  std::vector<int> influences;
  std::vector<std::vector<int>> adjacency;
  const Eigen::MatrixX3d* V = nullptr;
  std::vector<Eigen::MatrixX3d> Y;  // per pose, the corresponding points
  double diagonal = 1.0;
};

std::vector<std::vector<RigidTransform>> fit_transforms(const Fit& f, const SkinWeights& w,
                                                        const std::vector<std::vector<RigidTransform>>* previous,
                                                        int reference, const RigOptions& o) {
  const int K = static_cast<int>(f.Y.size()), I = static_cast<int>(f.influences.size());
  std::vector<std::vector<RigidTransform>> T(K);
  parallel_for(K, o.threads, [&](int k) {
    const auto pts = twist_points(*f.V, w, f.Y[k], I, previous ? &(*previous)[k] : nullptr);
    T[k] = bone_transforms(*f.skeleton, f.influences, reference, k, pts);
  });
  return T;
}

SkinWeights fit_weights(const Fit& f, const std::vector<std::vector<RigidTransform>>& T, const SkinWeights& prior,
                        const RigOptions& o) {
  std::vector<std::vector<RigidTransform>> Tf;
  std::vector<Eigen::MatrixX3d> Yf;
  for (size_t k = 0; k < T.size(); ++k)
    if (o.fit_poses.empty() || o.fit_poses[k]) Tf.push_back(T[k]), Yf.push_back(f.Y[k]);
  FitSkinWeightsOptions fo = o.fit;
  fo.threads = o.threads;
  return fit_skin_weights(*f.V, Tf, Yf, prior, f.adjacency, f.diagonal, fo);
}

// Every vertex's normal turned by its influences' rotations, blended by its weights.
Eigen::MatrixX3d skinned_normals(const Eigen::MatrixX3d& N, const SkinWeights& w, const std::vector<RigidTransform>& T) {
  Eigen::MatrixX3d out(N.rows(), 3);
  for (Eigen::Index v = 0; v < N.rows(); ++v) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c)
      if (w.influence(v, c) >= 0) n += w.weight(v, c) * (T[w.influence(v, c)].R * N.row(v).transpose());
    out.row(v) = n.normalized().transpose();
  }
  return out;
}

}  // namespace

bool RigOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };

  if (!(correspondence_near > 0.0) || !(correspondence_f_scale > 0.0))
    return fail("correspondence_near and correspondence_f_scale must be > 0");
  if (alternations < 0 || alternations > 100) return fail("alternations must be in [0, 100]");
  if (closest_point_rounds < 0 || closest_point_rounds > 100) return fail("closest_point_rounds must be in [0, 100]");
  if (!(closest_point_reach >= 0.0)) return fail("closest_point_reach must be >= 0");
  if (threads < 0) return fail("threads must be >= 0");
  if (!(fit.lambda >= 0.0) || fit.max_influences < 1 || fit.max_influences > SkinWeights::kMaxInfluences)
    return fail("fit.lambda must be >= 0 and fit.max_influences in 1..4");
  return true;
}

RigSkeleton rig_skeleton(const ExtractResult& x) {
  RigSkeleton s;
  for (const auto& j : x.joints) s.names.push_back(j.name), s.parent.push_back(j.parent);
  s.joints = x.positions;
  return s;
}

Eigen::MatrixX3d skin_pose(const Rig& rig, const Mesh& reference, int pose, bool heat) {
  if (pose < 0 || pose >= static_cast<int>(rig.transforms.size())) throw InvalidInput("skin_pose: no pose " + std::to_string(pose));
  return linear_blend_skinning(reference.V(), heat ? rig.heat_weights : rig.weights, rig.transforms[pose]);
}

Rig build_rig(const std::vector<const Mesh*>& poses, const ExtractResult& x, const RigOptions& o,
              const Reporter& reporter) {
  std::string why;
  if (!o.is_valid(&why)) throw InvalidInput("rig options: " + why);
  const int N = static_cast<int>(poses.size()), R = x.reference;
  if (N < 2 || static_cast<int>(x.positions.size()) != N || static_cast<int>(x.f.size()) != N ||
      static_cast<int>(x.poses.size()) != N)
    throw InvalidInput("build_rig: the poses are not the extraction's (" + std::to_string(N) + " poses, the result has " +
                       std::to_string(x.positions.size()) + ")");
  for (int k = 0; k < N; ++k)
    if (!poses[k] || x.f[k].size() != poses[k]->num_vertices())
      throw InvalidInput("build_rig: pose " + std::to_string(k) + " is not the extraction's mesh");
  if (!o.fit_poses.empty() && static_cast<int>(o.fit_poses.size()) != N)
    throw InvalidInput("build_rig: fit_poses needs one entry per pose");
  const Mesh& ref = *poses[R];
  Rig rig;
  rig.reference = R;
  // 1. Hierarchy and influences.
  const RigSkeleton extracted = rig_skeleton(x);
  rig.root = rig_root(extracted, R, o.root);
  rig.skeleton = reroot_skeleton(extracted, rig.root);
  rig.bone_joint = rig_bones(rig.skeleton);
  rig.bfs_order = breadth_first_order(rig.skeleton);
  std::vector<BoneSegments> bones(rig.bone_joint.size());
  for (size_t b = 0; b < bones.size(); ++b) {
    const int c = rig.bone_joint[b];
    bones[b].emplace_back(x.positions[R].row(rig.skeleton.parent[c]).transpose(), x.positions[R].row(c).transpose());
  }
  reporter.progress("rig", 1.0 / 7.0);
  auto t0 = Clock::now();

  // Operators and geodesic solvers: the extraction's when it kept them.
  std::vector<std::shared_ptr<const PoseGeometry>> geo(N);
  for (int k = 0; k < N; ++k) rig.identical_connectivity.push_back(k == R || same_connectivity(ref, *poses[k]));
  parallel_for(N, o.threads, [&](int k) {
    if (k != R && rig.identical_connectivity[k]) return;
    if (x.geometry && static_cast<int>(x.geometry->size()) == N && (*x.geometry)[k].mesh == poses[k])
      geo[k] = std::shared_ptr<const PoseGeometry>(x.geometry, &(*x.geometry)[k]);
    else
      geo[k] = std::make_shared<const PoseGeometry>(pose_geometry(*poses[k]));
  });

  // 2. Bone heat.
  lap(reporter, "operators", t0);
  rig.heat_weights = bone_heat_weights(ref, bones, o.heat, &geo[R]->ops, reporter);
  lap(reporter, "bone heat", t0);
  reporter.progress("rig", 2.0 / 7.0);

  // 3. Correspondence.
  rig.correspondence.resize(N);
  {
    const Eigen::MatrixXd D = intrinsic_fields(x, *geo[R], R);
    const Eigen::MatrixXd S = field_scales(D, o);
    parallel_for(N, o.threads, [&](int k) {
      rig.correspondence[k] = rig.identical_connectivity[k]
                                  ? identity_correspondence(*poses[k])
                                  : intrinsic_correspondence(ref, D, S, *poses[k], intrinsic_fields(x, *geo[k], k));
    });
  }
  lap(reporter, "correspondence", t0);
  reporter.progress("rig", 3.0 / 7.0);

  fit_rig(rig, poses, o, reporter);
  return rig;
}

void fit_rig(Rig& rig, const std::vector<const Mesh*>& poses, const RigOptions& o, const Reporter& reporter) {
  std::string why;
  if (!o.is_valid(&why)) throw InvalidInput("rig options: " + why);
  const int N = static_cast<int>(rig.correspondence.size()), R = rig.reference;
  if (static_cast<int>(poses.size()) != N) throw InvalidInput("fit_rig: one mesh per pose of the rig is needed");
  if (!o.fit_poses.empty() && static_cast<int>(o.fit_poses.size()) != N)
    throw InvalidInput("fit_rig: fit_poses needs one entry per pose");
  const Mesh& ref = *poses[R];
  auto t0 = Clock::now();
  // 4-6. Transforms and weights, in turn; the correspondence refined after skinning.
  Fit f;
  f.skeleton = &rig.skeleton;
  f.influences = rig.bone_joint;
  f.adjacency = bone_adjacency(rig.skeleton, rig.bone_joint);
  f.V = &ref.V();
  f.diagonal = ref.bbox_diagonal();
  for (const auto& c : rig.correspondence) f.Y.push_back(c.position);
  // The twist from the initial correspondence, then rounds of skinning by bone heat and closest points on the poses of
  // their own triangulation, the twist fitted again after each.
  rig.transforms = fit_transforms(f, rig.heat_weights, nullptr, R, o);
  reporter.progress("rig", 4.0 / 7.0);
  const Eigen::MatrixX3d normals = vertex_normals(ref);
  std::vector<std::unique_ptr<ClosestPointQuery>> queries(N);
  if (o.closest_point_rounds > 0)
    parallel_for(N, o.threads, [&](int k) {
      if (!rig.identical_connectivity[k]) queries[k] = std::make_unique<ClosestPointQuery>(*poses[k]);
    });
  for (int round = 0; round < o.closest_point_rounds; ++round) {
    std::vector<int> moved(N, 0);
    parallel_for(N, o.threads, [&](int k) {
      if (rig.identical_connectivity[k]) return;
      const ClosestPointQuery& query = *queries[k];
      moved[k] = refine_by_closest_point(rig.correspondence[k], *poses[k], query,
                                         linear_blend_skinning(ref.V(), rig.heat_weights, rig.transforms[k]),
                                         skinned_normals(normals, rig.heat_weights, rig.transforms[k]),
                                         o.closest_point_reach * f.diagonal);
      f.Y[k] = rig.correspondence[k].position;
    });
    int total = 0;
    for (int m : moved) total += m;
    reporter.debug("rig: " + std::to_string(total) + " corresponding points at their skinned vertex's closest point");
    rig.transforms = fit_transforms(f, rig.heat_weights, nullptr, R, o);
  }
  lap(reporter, "closest points and twists", t0);
  reporter.progress("rig", 5.0 / 7.0);
  // Weights fitted to the examples, then twists and weights in turn.
  rig.weights = fit_weights(f, rig.transforms, rig.heat_weights, o);
  for (int a = 0; a < o.alternations; ++a) {
    rig.transforms = fit_transforms(f, rig.weights, &rig.transforms, R, o);
    rig.weights = fit_weights(f, rig.transforms, rig.heat_weights, o);
  }
  lap(reporter, "weights and twists", t0);
  reporter.progress("rig", 6.0 / 7.0);

  // 7. Pose parameters.
  rig.pose_parameters = pose_parameters(rig.skeleton, rig.bone_joint, rig.transforms, R);
  reporter.progress("rig", 1.0);
}

}  // namespace hskel
