#include "hskel/rig/bone_heat_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "hskel/core/error.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/mesh/ray_caster.h"

namespace hskel {
namespace {

// A vertex nearer its bone than this (/ diagonal) counts as this near: 1/d^2 stays within what a factorisation
// resolves beside the Laplacian's entries (a vertex on a bone, like a capped tube's end centre, would give infinity).
constexpr double kNearestDistance = 1e-3;

// Per vertex: the influence(s) it attaches to (nearest seen bone, ties shared) and that bone's distance.
struct Attachment {
  std::vector<std::vector<int>> owner;  // per vertex
  Eigen::VectorXd distance;             // per vertex, in units of the diagonal
  int unseen = 0;                       // vertices that see no bone
};

Attachment attach(const Mesh& mesh, const std::vector<BoneSegments>& bones, const BoneHeatOptions& o) {
  const double diag = mesh.bbox_diagonal();
  const int n = mesh.num_vertices(), B = static_cast<int>(bones.size());
  std::unique_ptr<RayCaster> rays;
  if (o.visibility) rays = std::make_unique<RayCaster>(mesh);
  Attachment a;
  a.owner.resize(n);
  a.distance.resize(n);
  struct Candidate {
    double d;
    int influence;
    Eigen::Vector3d point;
  };
  std::vector<Candidate> cand;
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3d x = mesh.V().row(v).transpose();
    cand.clear();
    for (int i = 0; i < B; ++i) {
      Candidate best{std::numeric_limits<double>::infinity(), i, x};
      for (const auto& [p, q] : bones[i]) {
        const Eigen::Vector3d d = q - p;
        const double len2 = d.squaredNorm();
        const double s = len2 > 0.0 ? std::clamp((x - p).dot(d) / len2, 0.0, 1.0) : 0.0;
        const Eigen::Vector3d y = p + s * d;
        const double dist = (x - y).norm();
        if (dist < best.d) best = {dist, i, y};
      }
      if (std::isfinite(best.d)) cand.push_back(best);
    }
    std::sort(cand.begin(), cand.end(), [](const Candidate& l, const Candidate& r) { return l.d < r.d; });
    const Candidate* seen = nullptr;
    for (const Candidate& c : cand)
      if (!rays || rays->segment_free(x, c.point, o.ray_margin * diag)) {
        seen = &c;
        break;
      }
    if (!seen) seen = &cand.front(), ++a.unseen;
    const double limit = seen->d * (1.0 + o.tie_tolerance);
    for (const Candidate& c : cand)
      if (c.d <= limit && (c.influence == seen->influence || !rays || rays->segment_free(x, c.point, o.ray_margin * diag)))
        a.owner[v].push_back(c.influence);
    a.distance[v] = std::max(seen->d / diag, kNearestDistance);
  }
  return a;
}

}  // namespace

SkinWeights sparsify_weights(const Eigen::MatrixXd& dense, double min_weight, int max_influences) {
  const int n = static_cast<int>(dense.rows()), m = static_cast<int>(dense.cols());
  const int K = std::min(max_influences, SkinWeights::kMaxInfluences);
  SkinWeights out;
  out.influence.setConstant(n, SkinWeights::kMaxInfluences, -1);
  out.weight.setZero(n, SkinWeights::kMaxInfluences);
  std::vector<int> order(m);
  for (int v = 0; v < n; ++v) {
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + std::min(K, m), order.end(),
                      [&](int a, int b) { return dense(v, a) > dense(v, b) || (dense(v, a) == dense(v, b) && a < b); });
    double sum = 0.0;
    int kept = 0;
    for (int k = 0; k < std::min(K, m); ++k) {
      const double w = std::max(dense(v, order[k]), 0.0);
      if (k > 0 && !(w >= min_weight)) break;
      out.influence(v, kept) = order[k], out.weight(v, kept) = w, sum += w, ++kept;
    }
    if (sum > 0.0) {
      out.weight.row(v) /= sum;
    } else {
      out.weight(v, 0) = 1.0;  // every weight was 0: the largest influence takes the vertex
    }
  }
  return out;
}

SkinWeights bone_heat_weights(const Mesh& mesh, const std::vector<BoneSegments>& bones, const BoneHeatOptions& o,
                              const MeshOperators* given_ops, const Reporter& reporter) {
  if (bones.empty()) throw InvalidInput("bone_heat_weights: the skeleton has no influence");
  bool any = false;
  for (const auto& b : bones)
    for (const auto& [p, q] : b) {
      if (!p.allFinite() || !q.allFinite()) throw InvalidInput("bone_heat_weights: a bone has a non-finite end");
      any = true;
    }
  if (!any) throw InvalidInput("bone_heat_weights: no influence owns a bone");
  MeshOperators own;
  if (!given_ops) own = mesh_operators(mesh);
  const MeshOperators& ops = given_ops ? *given_ops : own;
  const int n = mesh.num_vertices(), B = static_cast<int>(bones.size());
  const Attachment a = attach(mesh, bones, o);
  if (a.unseen > 0)
    reporter.debug("bone heat: " + std::to_string(a.unseen) + " of " + std::to_string(n) +
                   " vertices see no bone and take their nearest");
  // Areas in units of the diagonal, as the distances: M H has no unit.
  const double diag2 = mesh.bbox_diagonal() * mesh.bbox_diagonal();
  Eigen::VectorXd mh(n);
  std::vector<int> fixed;
  for (int v = 0; v < n; ++v) {
    mh[v] = ops.vertex_area[v] / diag2 / (a.distance[v] * a.distance[v]);
    if (!(ops.vertex_area[v] > 0.0)) fixed.push_back(v);  // no area: its weight is its attachment
  }
  Eigen::SparseMatrix<double> A = ops.L;
  for (int v = 0; v < n; ++v) A.coeffRef(v, v) += mh[v];
  const CholeskySolver solver(A, fixed, o.solver, &ops.elimination_order);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, B), fixed_values = Eigen::MatrixXd::Zero(fixed.size(), B);
  for (int v = 0; v < n; ++v)
    for (int i : a.owner[v]) rhs(v, i) = mh[v] / static_cast<double>(a.owner[v].size());
  for (size_t f = 0; f < fixed.size(); ++f)
    for (int i : a.owner[fixed[f]]) fixed_values(f, i) = 1.0 / static_cast<double>(a.owner[fixed[f]].size());
  const Eigen::MatrixXd W = solver.solve(rhs, fixed_values);
  return sparsify_weights(W, o.min_weight);
}

}  // namespace hskel
