// Retrieval scores of a distance matrix on a labelled collection: the measures of the Princeton Shape
// Benchmark (Shilane et al. 2004) that the SHREC watertight track reports (paper §4.4, Fig. 17). Every shape
// is a query; its ranked list is every other shape by increasing distance (ties by index); C is the query's
// class, |C| - 1 the number of relevant shapes in the list.
//   nearest neighbour  the fraction of queries whose first retrieved shape is of their class
//   first tier         the fraction of the |C| - 1 relevant shapes among the first |C| - 1 retrieved
//   second tier        the same among the first 2 (|C| - 1) retrieved
//   E-measure          2 / (1/P + 1/R) over the first 32 retrieved: P = relevant / 32, R = relevant / (|C| -
//   1)
//                      (0 when none of them is relevant)
//   DCG                sum_i G_i / log2(i) (G_1 for i = 1; G_i = 1 for a relevant i-th shape), over the ideal
//                      list's 1 + sum_{i=2}^{|C|-1} 1 / log2(i)
//   precision/recall   per query, the precision k / r_k at the rank r_k of its k-th relevant shape (recall
//                      k / (|C| - 1)), interpolated at the recall levels (the best precision at any recall at
//                      least the level), then averaged over the queries
// Scores are averaged over the queries whose class has at least two shapes (others have nothing to retrieve).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hskel {

struct RetrievalScores {
  double nearest_neighbour = 0.0, first_tier = 0.0, second_tier = 0.0, e_measure = 0.0, dcg = 0.0;
  std::vector<double> recall;     // the recall levels
  std::vector<double> precision;  // the mean interpolated precision at each level
  int queries = 0;                // queries scored
  // Per query (every shape; NaN for a query of a class of one): its scores, as above.
  std::vector<double> query_nearest_neighbour, query_first_tier, query_second_tier, query_e_measure,
      query_dcg;
};

struct RetrievalScoreOptions {
  int e_measure_count = 32;  // retrieved shapes the E-measure looks at [Shilane et al.]
  int recall_levels = 20;    // the precision/recall curve at recall 1/levels, 2/levels, ..., 1
};

// D: #S by #S distances (symmetric, or each row a query's distances; the diagonal is not used); labels: #S
// class ids. Throws InvalidInput for a non-square D, a label count that does not match, a non-finite
// distance, or a collection with no class of two shapes.
RetrievalScores retrieval_scores(const Eigen::MatrixXd& D, const std::vector<int>& labels,
                                 const RetrievalScoreOptions& options = {});

// Class ids of names: the i-th distinct name (in order of first appearance) gets id i.
std::vector<int> class_ids(const std::vector<std::string>& names);

}  // namespace hskel
