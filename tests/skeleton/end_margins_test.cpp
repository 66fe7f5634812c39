// The end margins of a branch: a cylinder, a cone's tip and a blunt tip, with known distances to the ends.
#include "skeleton/end_margins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hskel/core/error.h"

namespace hskel {
namespace {

constexpr double kMargin = 1.5, kTaper = 0.75;

// 101 positions 0.01 apart.
std::vector<double> arc() {
  std::vector<double> s;
  for (int t = 0; t <= 100; ++t) s.push_back(0.01 * t);
  return s;
}

TEST(EndMargins, WeightIsASmoothStepAcrossTheMargin) {
  EXPECT_DOUBLE_EQ(end_margin_weight(0.0, kMargin, kTaper), 0.0);
  EXPECT_DOUBLE_EQ(end_margin_weight(kMargin - kTaper, kMargin, kTaper), 0.0);
  EXPECT_DOUBLE_EQ(end_margin_weight(kMargin, kMargin, kTaper), 0.5);
  EXPECT_DOUBLE_EQ(end_margin_weight(kMargin + kTaper, kMargin, kTaper), 1.0);
  EXPECT_DOUBLE_EQ(end_margin_weight(10.0, kMargin, kTaper), 1.0);
  // Increasing in between, and symmetric about the margin.
  EXPECT_LT(end_margin_weight(1.0, kMargin, kTaper), end_margin_weight(1.2, kMargin, kTaper));
  EXPECT_NEAR(end_margin_weight(kMargin - 0.3, kMargin, kTaper) + end_margin_weight(kMargin + 0.3, kMargin, kTaper),
              1.0, 1e-12);
  // No taper: a hard step at the margin.
  EXPECT_EQ(end_margin_weight(1.49, kMargin, 0.0), 0.0);
  EXPECT_EQ(end_margin_weight(1.5, kMargin, 0.0), 1.0);
}

TEST(EndMargins, CylinderHasMarginsOfItsRadiusAtBothEnds) {
  // Radius 0.1: the margin covers 0.15 of arc length at each end, with or without the pointed-tip rule (the tip is
  // as wide as the median).
  const std::vector<double> s = arc(), radius(s.size(), 0.1);
  for (double ratio : {0.0, 0.25}) {
    const std::vector<double> w = end_margins(s, radius, kMargin, kTaper, ratio);
    ASSERT_EQ(w.size(), s.size());
    for (size_t t = 0; t < s.size(); ++t) {
      const double from_end = std::min(s[t], 1.0 - s[t]) / 0.1;
      EXPECT_NEAR(w[t], end_margin_weight(from_end, kMargin, kTaper), 1e-12) << t;
    }
    EXPECT_NEAR(w[15], 0.5, 1e-9);
    EXPECT_NEAR(w[85], 0.5, 1e-9);
    EXPECT_EQ(w[7], 0.0);
    EXPECT_EQ(w[50], 1.0);
  }
}

// A limb of radius 0.1 up to s = 0.7, then a cone to the tip at s = 1: radius 0.3 (1 - s), so that the distance
// to the tip over the local radius is 3.33 all along the cone; the tip's section (the last) has radius 0.003.
std::vector<double> pointed_radius() {
  std::vector<double> r;
  for (double s : arc()) r.push_back(s <= 0.7 ? 0.1 : std::max(0.003, 0.3 * (1.0 - s)));
  return r;
}

TEST(EndMargins, ConeTipIsCoveredInTheMedianRadius) {
  const std::vector<double> s = arc(), radius = pointed_radius();
  // In local radii alone the cone is never in the margin, right up to its last section.
  const std::vector<double> local = end_margins(s, radius, kMargin, kTaper, 0.0);
  for (int t = 90; t <= 99; ++t) EXPECT_EQ(local[t], 1.0) << t;
  // The tip's radius 0.003 is under 0.25 of the median, 0.1: its margin is 1.5 median radii, 0.15 from the tip.
  const std::vector<double> w = end_margins(s, radius, kMargin, kTaper, 0.25);
  for (int t = 93; t <= 100; ++t) EXPECT_EQ(w[t], 0.0) << t;  // within 0.75 median radii of the tip
  EXPECT_NEAR(w[85], 0.5, 1e-9);                              // 1.5 median radii, where the local radius is 0.045
  for (int t = 23; t <= 77; ++t) EXPECT_EQ(w[t], 1.0) << t;  // 2.25 radii and more from either end
  // The start keeps its margin in local radii.
  for (int t = 0; t <= 20; ++t) EXPECT_EQ(w[t], local[t]) << t;
  // With a ratio of 0.02 the tip (0.03 of the median) is not pointed: local radii.
  EXPECT_EQ(end_margins(s, radius, kMargin, kTaper, 0.02), local);
  // The rule is the last position's alone: the same limb reversed (the cone at the start, a blunt last position) keeps
  // local radii at both ends.
  std::vector<double> reversed(radius.rbegin(), radius.rend());
  EXPECT_EQ(end_margins(s, reversed, kMargin, kTaper, 0.25), end_margins(s, reversed, kMargin, kTaper, 0.0));
}

TEST(EndMargins, BluntTipKeepsItsLocalRadius) {
  // A limb that narrows to half its radius at the tip (a paw): 0.5 of the median, not pointed at 0.25.
  const std::vector<double> s = arc();
  std::vector<double> radius;
  for (double x : s) radius.push_back(x <= 0.5 ? 0.1 : 0.1 - 0.1 * (x - 0.5));
  EXPECT_EQ(end_margins(s, radius, kMargin, kTaper, 0.25), end_margins(s, radius, kMargin, kTaper, 0.0));
  // The local margin there: 1.5 local radii of 0.05-0.06 from the tip, less than the median's 0.15.
  const std::vector<double> w = end_margins(s, radius, kMargin, kTaper, 0.25);
  EXPECT_GT(w[88], 0.5);
}

TEST(EndMargins, InvalidInput) {
  const std::vector<double> s = arc(), radius(s.size(), 0.1);
  EXPECT_THROW(end_margins(s, std::vector<double>(3, 0.1), kMargin, kTaper, 0.25), InvalidInput);
  EXPECT_THROW(end_margins(s, radius, -1.0, 0.0, 0.25), InvalidInput);
  EXPECT_THROW(end_margins(s, radius, kMargin, 2.0, 0.25), InvalidInput);
  EXPECT_THROW(end_margins(s, radius, kMargin, kTaper, -0.1), InvalidInput);
  std::vector<double> bad = radius;
  bad[4] = std::nan("");
  EXPECT_THROW(end_margins(s, bad, kMargin, kTaper, 0.25), InvalidInput);
  EXPECT_TRUE(end_margins({}, {}, kMargin, kTaper, 0.25).empty());
}

}  // namespace
}  // namespace hskel
