// The four histogram distances on hand-computed examples.
#include "hskel/signature/histogram_distance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hskel/core/error.h"

namespace hskel {
namespace {

TEST(HistogramDistance, HandComputedValues) {
  Eigen::VectorXd a(4), b(4);
  a << 0.5, 0.5, 0.0, 0.0;
  b << 0.0, 0.5, 0.5, 0.0;
  EXPECT_DOUBLE_EQ(histogram_distance(a, b, HistogramDistance::l1), 1.0);
  EXPECT_DOUBLE_EQ(histogram_distance(a, b, HistogramDistance::l2), std::sqrt(0.5));
  // 1/2 (0.25 / 0.5 + 0 + 0.25 / 0.5), the empty last bin left out.
  EXPECT_DOUBLE_EQ(histogram_distance(a, b, HistogramDistance::chi_squared), 0.5);
  // Half the mass moves two bins of width 1/4: cumulative differences 0.5, 0.5, 0, 0.
  EXPECT_DOUBLE_EQ(histogram_distance(a, b, HistogramDistance::emd), 0.25);
  for (HistogramDistance d : all_histogram_distances()) {
    EXPECT_DOUBLE_EQ(histogram_distance(a, a, d), 0.0) << to_string(d);
    EXPECT_DOUBLE_EQ(histogram_distance(a, b, d), histogram_distance(b, a, d)) << to_string(d);
    EXPECT_EQ(histogram_distance_from_string(to_string(d)), d);
  }
}

TEST(HistogramDistance, EmdGrowsWithTheShiftUnlikeBinToBinDistances) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(10), b = a, c = a;
  a[0] = 1.0, b[1] = 1.0, c[5] = 1.0;
  EXPECT_DOUBLE_EQ(histogram_distance(a, b, HistogramDistance::l1),
                   histogram_distance(a, c, HistogramDistance::l1));
  EXPECT_NEAR(histogram_distance(a, b, HistogramDistance::emd), 0.1, 1e-15);
  EXPECT_NEAR(histogram_distance(a, c, HistogramDistance::emd), 0.5, 1e-15);
}

TEST(HistogramDistance, FailurePaths) {
  EXPECT_THROW(histogram_distance(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(4), HistogramDistance::l1),
               InvalidInput);
  EXPECT_THROW(
      histogram_distance(Eigen::VectorXd::Constant(2, NAN), Eigen::VectorXd::Zero(2), HistogramDistance::l1),
      InvalidInput);
  EXPECT_THROW(histogram_distance_from_string("cosine"), InvalidInput);
}

}  // namespace
}  // namespace hskel
