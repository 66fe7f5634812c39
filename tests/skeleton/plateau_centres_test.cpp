// A joint at the centre of its score's plateau: score profiles with known centres.
#include "skeleton/plateau_centres.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {
namespace {

std::vector<double> uniform_arc(size_t n, double step = 1.0) {
  std::vector<double> s(n);
  for (size_t i = 0; i < n; ++i) s[i] = step * static_cast<double>(i);
  return s;
}

int argmax(const std::vector<double>& v) {
  return static_cast<int>(std::distance(v.begin(), std::max_element(v.begin(), v.end())));
}

TEST(PlateauCentres, ABroadBumpGivesOneCentreWhereverItsRippleLifts) {
  // A flat-topped bump over arc length 0.35-0.65, a ripple of 3% of its height on one flank or the other: the
  // highest points are 6 positions apart, the centres are the bump's middle on both.
  const std::vector<double> s = uniform_arc(101, 0.01);
  std::vector<int> peaks, centres;
  for (double ripple : {0.42, 0.58}) {
    std::vector<double> score(s.size());
    for (size_t i = 0; i < s.size(); ++i)
      score[i] = std::exp(-std::pow((s[i] - 0.5) / 0.15, 4)) + 0.03 * std::exp(-std::pow((s[i] - ripple) / 0.03, 2));
    const int peak = argmax(score);
    peaks.push_back(peak);
    const std::vector<int> c = plateau_centres({peak}, score, s, std::vector<bool>(s.size(), true), 0.2);
    ASSERT_EQ(c.size(), 1u);
    centres.push_back(c[0]);
  }
  EXPECT_GE(peaks[1] - peaks[0], 6);
  EXPECT_EQ(centres[0], 50);
  EXPECT_EQ(centres[1], 50);
}

TEST(PlateauCentres, TheCentreIsTheMeanArcLengthOfTheRun) {
  // Level 0.8 of the peak (1.0 at 2): the run is 2-4 however little 3 and 4 clear the level, so its centre is at 3.
  const std::vector<double> score{0.0, 0.5, 1.0, 0.85, 0.81, 0.5, 0.0};
  const std::vector<bool> all(score.size(), true);
  EXPECT_EQ(plateau_centres({2}, score, uniform_arc(score.size()), all, 0.2), std::vector<int>{3});
  // The arc lengths count, not the indices. A run on both sides (1-4): evenly spaced, its centre is at 2.5, a tie
  // that keeps the maximum at 2; with positions 3 and 4 farther on (arc lengths 3.5 and 6) it is at 3.125, nearest
  // position 3.
  const std::vector<double> both{0.0, 0.9, 1.0, 0.9, 0.9, 0.0};
  const std::vector<bool> all6(both.size(), true);
  EXPECT_EQ(plateau_centres({2}, both, uniform_arc(both.size()), all6, 0.2), std::vector<int>{2});
  EXPECT_EQ(plateau_centres({2}, both, {0.0, 1.0, 2.0, 3.5, 6.0, 7.0}, all6, 0.2), std::vector<int>{3});
  // A sharp peak (its neighbours below the level) and fraction 0 leave the maximum where it is, even on a flat top.
  EXPECT_EQ(plateau_centres({2}, {0.0, 0.5, 1.0, 0.7, 0.0}, uniform_arc(5), std::vector<bool>(5, true), 0.2),
            std::vector<int>{2});
  EXPECT_EQ(plateau_centres({2}, score, uniform_arc(score.size()), all, 0.0), std::vector<int>{2});
  EXPECT_EQ(plateau_centres({1}, {0.0, 1.0, 1.0, 1.0, 0.0}, uniform_arc(5), std::vector<bool>(5, true), 0.0),
            std::vector<int>{1});
  // A position that is not allowed (a margin) ends the run.
  std::vector<bool> margin = all;
  margin[4] = false;
  EXPECT_EQ(plateau_centres({2}, score, uniform_arc(score.size()), margin, 0.2), std::vector<int>{2});
}

TEST(PlateauCentres, NeighboursShareNoPositionAndStayInOrder) {
  // Two peaks with a high saddle between them: each run stops half the way to the other peak (2-4 and 6-8),
  // so they move towards each other, to 3 and 7, and not both to the middle (5).
  const std::vector<double> score{0.0, 0.5, 1.0, 0.95, 0.95, 0.95, 0.95, 0.95, 1.0, 0.5, 0.0};
  const std::vector<bool> all(score.size(), true);
  EXPECT_EQ(plateau_centres({2, 8}, score, uniform_arc(score.size()), all, 0.2), (std::vector<int>{3, 7}));
  // Adjacent maxima stay apart.
  const std::vector<double> flat(8, 1.0);
  const std::vector<int> c = plateau_centres({3, 4}, flat, uniform_arc(flat.size()), std::vector<bool>(8, true), 0.5);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_LT(c[0], c[1]);
  EXPECT_TRUE(plateau_centres({}, flat, uniform_arc(flat.size()), std::vector<bool>(8, true), 0.2).empty());
}

TEST(PlateauCentres, InvalidInputThrows) {
  const std::vector<double> score{0.0, 1.0, 0.0};
  const std::vector<double> s = uniform_arc(3);
  const std::vector<bool> all(3, true);
  EXPECT_THROW(plateau_centres({1}, score, {0.0, 1.0}, all, 0.2), InvalidInput);
  EXPECT_THROW(plateau_centres({1}, score, s, {true, true}, 0.2), InvalidInput);
  EXPECT_THROW(plateau_centres({1}, score, s, all, 1.0), InvalidInput);
  EXPECT_THROW(plateau_centres({1}, score, s, all, -0.1), InvalidInput);
  EXPECT_THROW(plateau_centres({3}, score, s, all, 0.2), InvalidInput);
  EXPECT_THROW(plateau_centres({1, 1}, score, s, all, 0.2), InvalidInput);
  EXPECT_THROW(plateau_centres({1}, score, s, {true, false, true}, 0.2), InvalidInput);
}

}  // namespace
}  // namespace hskel
