#include "hskel/rig/fit_skin_weights.h"

#include <algorithm>
#include <set>
#include <string>

#include "hskel/core/error.h"
#include "hskel/core/parallel_for.h"
#include "hskel/solver/simplex_least_squares.h"

namespace hskel {
namespace {

// The weights of one vertex on `cand`: the data rows A (3K by #cand) and b, then the simplex problem.
Eigen::VectorXd solve_vertex(const Eigen::Vector3d& x, const std::vector<int>& cand,
                             const std::vector<std::vector<RigidTransform>>& T, const std::vector<Eigen::MatrixX3d>& Y,
                             Eigen::Index v, const Eigen::VectorXd& prior, double scale, double lambda) {
  const int K = static_cast<int>(T.size()), C = static_cast<int>(cand.size());
  Eigen::MatrixXd A(3 * K, C);
  Eigen::VectorXd b(3 * K);
  for (int k = 0; k < K; ++k) {
    for (int c = 0; c < C; ++c) A.block<3, 1>(3 * k, c) = T[k][cand[c]].apply(x) * scale;
    b.segment<3>(3 * k) = Y[k].row(v).transpose() * scale;
  }
  return simplex_least_squares(A, b, lambda, prior).w;
}

}  // namespace

SkinWeights fit_skin_weights(const Eigen::MatrixX3d& V, const std::vector<std::vector<RigidTransform>>& T,
                             const std::vector<Eigen::MatrixX3d>& Y, const SkinWeights& prior,
                             const std::vector<std::vector<int>>& adjacency, double diagonal,
                             const FitSkinWeightsOptions& o) {
  if (T.empty() || T.size() != Y.size()) throw InvalidInput("fit_skin_weights: one target set per pose is needed");
  for (const auto& y : Y)
    if (y.rows() != V.rows()) throw InvalidInput("fit_skin_weights: one target per vertex is needed");
  if (prior.num_vertices() != V.rows()) throw InvalidInput("fit_skin_weights: one prior row per vertex is needed");
  if (!(o.lambda >= 0.0) || o.max_influences < 1 || o.max_influences > SkinWeights::kMaxInfluences ||
      o.neighbourhood < 0)
    throw InvalidInput("fit_skin_weights: lambda must be >= 0, max_influences in 1..4, neighbourhood >= 0");
  if (!(diagonal > 0.0)) throw InvalidInput("fit_skin_weights: the diagonal must be > 0");
  const int B = static_cast<int>(adjacency.size());
  for (const auto& t : T)
    if (static_cast<int>(t.size()) != B) throw InvalidInput("fit_skin_weights: one transform per influence is needed");
  // Scaled so that the data term is (1/K) sum |.|^2 / d^2.
  const double scale = 1.0 / (diagonal * std::sqrt(static_cast<double>(T.size())));
  SkinWeights out;
  out.influence.setConstant(V.rows(), SkinWeights::kMaxInfluences, -1);
  out.weight.setZero(V.rows(), SkinWeights::kMaxInfluences);
  parallel_for(static_cast<int>(V.rows()), o.threads, [&](int v) {
    std::set<int> cand;
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c)
      if (prior.influence(v, c) >= 0) cand.insert(prior.influence(v, c));
    for (int step = 0; step < o.neighbourhood; ++step) {
      const std::set<int> now = cand;
      for (int i : now)
        for (int n : adjacency[i]) cand.insert(n);
    }
    std::vector<int> list(cand.begin(), cand.end());
    auto prior_on = [&](const std::vector<int>& l) {
      Eigen::VectorXd p = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(l.size()));
      for (int c = 0; c < SkinWeights::kMaxInfluences; ++c)
        for (size_t i = 0; i < l.size(); ++i)
          if (l[i] == prior.influence(v, c)) p[static_cast<Eigen::Index>(i)] = prior.weight(v, c);
      return p;
    };
    const Eigen::Vector3d x = V.row(v).transpose();
    Eigen::VectorXd w = solve_vertex(x, list, T, Y, v, prior_on(list), scale, o.lambda);
    if ((w.array() > 0.0).count() > o.max_influences) {
      std::vector<int> order(list.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
      std::sort(order.begin(), order.end(), [&](int a, int b) { return w[a] > w[b]; });
      std::vector<int> kept;
      for (int i = 0; i < o.max_influences; ++i) kept.push_back(list[order[i]]);
      std::sort(kept.begin(), kept.end());
      list = kept;
      w = solve_vertex(x, list, T, Y, v, prior_on(list), scale, o.lambda);
    }
    std::vector<int> order(list.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return w[a] > w[b] || (w[a] == w[b] && list[a] < list[b]); });
    int slot = 0;
    for (int i : order) {
      if (slot == o.max_influences || (slot > 0 && !(w[i] > 0.0))) break;
      out.influence(v, slot) = list[i], out.weight(v, slot) = w[i], ++slot;
    }
    out.weight.row(v) /= out.weight.row(v).sum();
  });
  return out;
}

}  // namespace hskel
