#include "hskel/core/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "hskel/core/error.h"

namespace hskel {
namespace {

double total(const Eigen::MatrixXd& c, const std::vector<int>& a) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += c(i, a[i]);
  return s;
}

TEST(Assignment, KnownOptimum) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3, 2, 0, 5, 3, 2, 2;  // optimum: 0->1, 1->0, 2->2 = 1 + 2 + 2 = 5
  const auto a = min_cost_assignment(c);
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(total(c, a), 5.0);
}

TEST(Assignment, MatchesBruteForceOnRandomRectangular) {
  srand(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd c = Eigen::MatrixXd::Random(4, 6).array() + 1.0;
    const auto a = min_cost_assignment(c);
    std::vector<int> cols(6);
    std::iota(cols.begin(), cols.end(), 0);
    double best = 1e300;
    do {
      double s = 0;
      for (int i = 0; i < 4; ++i) s += c(i, cols[i]);
      best = std::min(best, s);
    } while (std::next_permutation(cols.begin(), cols.end()));
    EXPECT_NEAR(total(c, a), best, 1e-12);
  }
}

TEST(Assignment, ForbiddenPairsAndErrors) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd c(2, 2);
  c << inf, 1, inf, 2;  // row 0 and 1 both only fit column 1
  const auto a = min_cost_assignment(c);
  EXPECT_TRUE((a[0] == 1 && a[1] == -1) || (a[0] == -1 && a[1] == 1));
  EXPECT_THROW(min_cost_assignment(Eigen::MatrixXd::Zero(3, 2)), InvalidInput);
}

}  // namespace
}  // namespace hskel
