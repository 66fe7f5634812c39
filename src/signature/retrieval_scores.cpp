#include "hskel/signature/retrieval_scores.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "hskel/core/error.h"

namespace hskel {

std::vector<int> class_ids(const std::vector<std::string>& names) {
  std::map<std::string, int> id;
  std::vector<int> out;
  for (const auto& n : names) {
    auto it = id.find(n);
    if (it == id.end()) it = id.emplace(n, static_cast<int>(id.size())).first;
    out.push_back(it->second);
  }
  return out;
}

namespace {

struct QueryScores {
  double nearest_neighbour, first_tier, second_tier, e_measure, dcg;
  std::vector<double> precision;  // interpolated, at each recall level
};

// The scores of query q, whose class has `relevant` other shapes (>= 1).
QueryScores score_query(const Eigen::MatrixXd& D, const std::vector<int>& labels, int q, int relevant,
                        const std::vector<double>& recall, const RetrievalScoreOptions& options) {
  const int n = static_cast<int>(D.rows());
  std::vector<int> list;
  for (int j = 0; j < n; ++j)
    if (j != q) list.push_back(j);
  std::stable_sort(list.begin(), list.end(), [&](int a, int b) { return D(q, a) < D(q, b); });
  auto hit = [&](int rank) { return labels[list[rank]] == labels[q]; };  // rank from 0
  auto hits_in_first = [&](int count) {
    int h = 0;
    for (int r = 0; r < std::min(count, static_cast<int>(list.size())); ++r) h += hit(r);
    return h;
  };
  QueryScores s;
  s.nearest_neighbour = hit(0) ? 1.0 : 0.0;
  s.first_tier = static_cast<double>(hits_in_first(relevant)) / relevant;
  s.second_tier = static_cast<double>(hits_in_first(2 * relevant)) / relevant;
  const int e_hits = hits_in_first(options.e_measure_count);
  const double P = static_cast<double>(e_hits) / options.e_measure_count;
  const double R = static_cast<double>(e_hits) / relevant;
  s.e_measure = e_hits > 0 ? 2.0 * P * R / (P + R) : 0.0;
  double dcg = 0.0, ideal = 0.0;
  for (int r = 0; r < static_cast<int>(list.size()); ++r)
    if (hit(r)) dcg += r == 0 ? 1.0 : 1.0 / std::log2(r + 1.0);
  for (int r = 0; r < relevant; ++r) ideal += r == 0 ? 1.0 : 1.0 / std::log2(r + 1.0);
  s.dcg = dcg / ideal;
  // Precision at each relevant shape's rank, then interpolated: the best precision at this recall or beyond.
  std::vector<double> precision_at;  // at recall (k + 1) / relevant
  int found = 0;
  for (int r = 0; r < static_cast<int>(list.size()) && found < relevant; ++r)
    if (hit(r)) precision_at.push_back(static_cast<double>(++found) / (r + 1));
  for (int k = static_cast<int>(precision_at.size()) - 2; k >= 0; --k)
    precision_at[k] = std::max(precision_at[k], precision_at[k + 1]);
  for (double level : recall) {
    // The first relevant shape whose recall reaches the level (with a tolerance for the levels' round-off).
    const int k = std::max(0, static_cast<int>(std::ceil(level * relevant - 1e-9)) - 1);
    s.precision.push_back(precision_at[std::min(k, relevant - 1)]);
  }
  return s;
}

}  // namespace

RetrievalScores retrieval_scores(const Eigen::MatrixXd& D, const std::vector<int>& labels,
                                 const RetrievalScoreOptions& options) {
  const int n = static_cast<int>(D.rows());
  if (D.cols() != n) throw InvalidInput("retrieval_scores: the distance matrix is not square");
  if (static_cast<int>(labels.size()) != n)
    throw InvalidInput("retrieval_scores: " + std::to_string(labels.size()) + " labels for " +
                       std::to_string(n) + " shapes");
  if (options.e_measure_count < 1 || options.recall_levels < 1)
    throw InvalidInput("retrieval_scores: e_measure_count and recall_levels must be >= 1");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && !std::isfinite(D(i, j)))
        throw InvalidInput("retrieval_scores: the distance of shapes " + std::to_string(i) + " and " +
                           std::to_string(j) + " is not finite");
  std::map<int, int> class_size;
  for (int l : labels) ++class_size[l];

  RetrievalScores s;
  for (int k = 1; k <= options.recall_levels; ++k)
    s.recall.push_back(static_cast<double>(k) / options.recall_levels);
  s.precision.assign(s.recall.size(), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto* v : {&s.query_nearest_neighbour, &s.query_first_tier, &s.query_second_tier, &s.query_e_measure,
                  &s.query_dcg})
    v->assign(n, nan);
  for (int q = 0; q < n; ++q) {
    const int relevant = class_size[labels[q]] - 1;
    if (relevant < 1) continue;
    const QueryScores r = score_query(D, labels, q, relevant, s.recall, options);
    s.query_nearest_neighbour[q] = r.nearest_neighbour;
    s.query_first_tier[q] = r.first_tier;
    s.query_second_tier[q] = r.second_tier;
    s.query_e_measure[q] = r.e_measure;
    s.query_dcg[q] = r.dcg;
    for (size_t l = 0; l < s.precision.size(); ++l) s.precision[l] += r.precision[l];
    ++s.queries;
  }
  if (s.queries == 0)
    throw InvalidInput("retrieval_scores: no class has two shapes, nothing can be retrieved");
  auto mean = [&](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v)
      if (std::isfinite(x)) sum += x;
    return sum / s.queries;
  };
  s.nearest_neighbour = mean(s.query_nearest_neighbour);
  s.first_tier = mean(s.query_first_tier);
  s.second_tier = mean(s.query_second_tier);
  s.e_measure = mean(s.query_e_measure);
  s.dcg = mean(s.query_dcg);
  for (double& p : s.precision) p /= s.queries;
  return s;
}

}  // namespace hskel
