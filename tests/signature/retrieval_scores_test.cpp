// SHREC / Princeton Shape Benchmark scores on a hand-made distance matrix, against values computed by hand.
#include "hskel/signature/retrieval_scores.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hskel/core/error.h"

namespace hskel {
namespace {

// Shapes 0-2 of class A, 3-4 of class B. Ranked lists (nearest first), relevant shapes marked *:
//   q0: 1* 3  2* 4      q1: 0* 2* 3 4      q2: 3 1* 0* 4      q3: 4* 0 2 1      q4: 3* 0 1 2
Eigen::MatrixXd hand_matrix() {
  Eigen::MatrixXd D(5, 5);
  D << 0, 1, 4, 2, 5,     //
      1, 0, 3, 6, 7,      //
      4, 3, 0, 2.5, 8,    //
      2, 6, 2.5, 0, 1.5,  //
      5, 7, 8, 1.5, 0;
  return D;
}

TEST(RetrievalScores, HandComputedValues) {
  RetrievalScoreOptions o;
  o.recall_levels = 2;
  const RetrievalScores s = retrieval_scores(hand_matrix(), {0, 0, 0, 1, 1}, o);
  EXPECT_EQ(s.queries, 5);
  // Nearest neighbour: q2's nearest (3) is of the other class.
  EXPECT_DOUBLE_EQ(s.nearest_neighbour, 4.0 / 5.0);
  // First tier: q0 and q2 find 1 of their 2 in the first 2; the others all.
  EXPECT_DOUBLE_EQ(s.first_tier, (0.5 + 1 + 0.5 + 1 + 1) / 5.0);
  EXPECT_DOUBLE_EQ(s.second_tier, 1.0);
  // E over the first 32 (here the whole list): class A, 2 hits: P = 2/32, R = 1, E = 2/17; class B: E = 2/33.
  EXPECT_NEAR(s.e_measure, (3 * 2.0 / 17.0 + 2 * 2.0 / 33.0) / 5.0, 1e-15);
  // DCG: q0 hits at ranks 1 and 3, (1 + 1/log2 3) / (1 + 1/log2 2); q2 at ranks 2 and 3, (1/log2 2 + 1/log2
  // 3) / 2.
  const double q0 = (1.0 + 1.0 / std::log2(3.0)) / 2.0;
  EXPECT_NEAR(s.dcg, (q0 + 1.0 + q0 + 1.0 + 1.0) / 5.0, 1e-15);
  EXPECT_NEAR(s.query_dcg[2], q0, 1e-15);
  // Precision at recall 1/2 and 1: q0 (1, 2/3), q2 (max(1/2, 2/3), 2/3), the others (1, 1).
  ASSERT_EQ(s.recall.size(), 2u);
  EXPECT_DOUBLE_EQ(s.recall[0], 0.5);
  EXPECT_NEAR(s.precision[0], (1 + 1 + 2.0 / 3.0 + 1 + 1) / 5.0, 1e-15);
  EXPECT_NEAR(s.precision[1], (2.0 / 3.0 + 1 + 2.0 / 3.0 + 1 + 1) / 5.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.query_nearest_neighbour[2], 0.0);
  EXPECT_DOUBLE_EQ(s.query_first_tier[0], 0.5);
}

TEST(RetrievalScores, EMeasureCountsOnlyTheFirstRetrieved) {
  RetrievalScoreOptions o;
  o.e_measure_count = 1;
  const RetrievalScores s = retrieval_scores(hand_matrix(), {0, 0, 0, 1, 1}, o);
  // First retrieved only: a hit gives P = 1, R = 1/2 (class A) or 1 (class B); q2 misses.
  EXPECT_NEAR(s.e_measure, (2 * (2.0 / 3.0) + 0.0 + 2 * 1.0) / 5.0, 1e-15);
}

TEST(RetrievalScores, ASingletonClassIsNotAQuery) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(6, 6, 10.0);
  D.topLeftCorner(5, 5) = hand_matrix();
  D(5, 5) = 0.0;
  const RetrievalScores s = retrieval_scores(D, {0, 0, 0, 1, 1, 2});
  EXPECT_EQ(s.queries, 5);
  EXPECT_TRUE(std::isnan(s.query_first_tier[5]));
  EXPECT_DOUBLE_EQ(s.nearest_neighbour, 0.8);
}

TEST(RetrievalScores, PerfectRetrievalScoresOne) {
  Eigen::MatrixXd D(4, 4);
  D << 0, 1, 9, 9, 1, 0, 9, 9, 9, 9, 0, 1, 9, 9, 1, 0;
  const RetrievalScores s = retrieval_scores(D, {0, 0, 1, 1});
  EXPECT_DOUBLE_EQ(s.nearest_neighbour, 1.0);
  EXPECT_DOUBLE_EQ(s.first_tier, 1.0);
  EXPECT_DOUBLE_EQ(s.dcg, 1.0);
  for (double p : s.precision) EXPECT_DOUBLE_EQ(p, 1.0);
}

TEST(RetrievalScores, ClassIdsAndFailurePaths) {
  EXPECT_EQ(class_ids({"cat", "dog", "cat", "eel"}), (std::vector<int>{0, 1, 0, 2}));
  EXPECT_THROW(retrieval_scores(Eigen::MatrixXd::Zero(2, 3), {0, 0}), InvalidInput);
  EXPECT_THROW(retrieval_scores(hand_matrix(), {0, 0, 1}), InvalidInput);
  EXPECT_THROW(retrieval_scores(hand_matrix(), {0, 1, 2, 3, 4}), InvalidInput);
  Eigen::MatrixXd bad = hand_matrix();
  bad(0, 1) = NAN;
  EXPECT_THROW(retrieval_scores(bad, {0, 0, 0, 1, 1}), InvalidInput);
}

}  // namespace
}  // namespace hskel
