// Arc-length resampling of isocurves: even spacing whatever the input's crowding, both ends of an open curve,
// degenerate curves, bad n.
#include "hskel/reeb/resample_isocurve.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hskel/core/error.h"

namespace hskel {
namespace {

// The unit square's boundary as a loop, its first side cut into `crowd` pieces and the others not at all
// (the points crowd as an isocurve's do across small triangles).
Isocurve crowded_square(int crowd) {
  Isocurve c;
  c.closed = true;
  c.points.resize(crowd + 3, 3);
  for (int i = 0; i < crowd; ++i) c.points.row(i) << static_cast<double>(i) / crowd, 0.0, 0.0;
  c.points.row(crowd) << 1.0, 0.0, 0.0;
  c.points.row(crowd + 1) << 1.0, 1.0, 0.0;
  c.points.row(crowd + 2) << 0.0, 1.0, 0.0;
  c.center << 0.5, 0.5, 0.0;
  return c;
}

TEST(ResampleIsocurve, LoopPointsAreEvenlySpacedAndCentred) {
  const Isocurve c = crowded_square(40);
  // The crossings' own mean sits near the crowded side; the evenly spread points' mean is the square's centre.
  EXPECT_LT(c.points.colwise().mean()(1), 0.1);
  const Eigen::MatrixX3d r = resample_isocurve(c, 8);
  ASSERT_EQ(r.rows(), 8);
  // Perimeter 4, steps of 0.5 starting a quarter step in: (0.25, 0), (0.75, 0), (1, 0.25), ...
  const double expect[8][2] = {{0.25, 0}, {0.75, 0}, {1, 0.25}, {1, 0.75}, {0.75, 1}, {0.25, 1}, {0, 0.75}, {0, 0.25}};
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(r(i, 0), expect[i][0], 1e-12) << i;
    EXPECT_NEAR(r(i, 1), expect[i][1], 1e-12) << i;
  }
  EXPECT_NEAR(r.colwise().mean()(0), 0.5, 1e-12);
  EXPECT_NEAR(r.colwise().mean()(1), 0.5, 1e-12);
}

// A loop's samples start at its point farthest from its centre, so they do not depend on where the loop's list of
// points begins (which the mesh's numbering decides).
TEST(ResampleIsocurve, LoopSamplesDoNotDependOnItsFirstPoint) {
  Isocurve c;
  c.closed = true;
  c.points.resize(5, 3);
  c.points << 0, 0, 0, 1, 0, 0, 3, 0.5, 0, 1, 1, 0, 0, 1, 0;
  c.center << 1.0, 0.5, 0.0;
  const Eigen::MatrixX3d r = resample_isocurve(c, 7);
  for (int shift = 1; shift < 5; ++shift) {
    Isocurve d = c;
    for (int i = 0; i < 5; ++i) d.points.row(i) = c.points.row((i + shift) % 5);
    EXPECT_LT((resample_isocurve(d, 7) - r).norm(), 1e-12) << "shift " << shift;
  }
  // The first sample lies half a step past the farthest point, (3, 0.5), along the loop.
  const double perimeter = 1.0 + 2.0 * std::sqrt(4.25) + 1.0 + 1.0;
  const double step = perimeter / 7.0;
  const Eigen::Vector3d towards = (c.points.row(3) - c.points.row(2)).normalized();
  EXPECT_LT((r.row(0).transpose() - (c.points.row(2).transpose() + 0.5 * step * towards)).norm(), 1e-12);
}

TEST(ResampleIsocurve, OpenCurveKeepsBothEnds) {
  Isocurve c;
  c.closed = false;
  c.points.resize(4, 3);
  c.points << 0, 0, 0, 0.1, 0, 0, 0.2, 0, 0, 3, 0, 0;
  const Eigen::MatrixX3d r = resample_isocurve(c, 4);
  ASSERT_EQ(r.rows(), 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r(i, 0), i * 1.0, 1e-12) << i;
  const Eigen::MatrixX3d mid = resample_isocurve(c, 1);
  ASSERT_EQ(mid.rows(), 1);
  EXPECT_NEAR(mid(0, 0), 1.5, 1e-12);
}

TEST(ResampleIsocurve, DegenerateCurvesAndBadCount) {
  Isocurve empty;
  EXPECT_EQ(resample_isocurve(empty, 5).rows(), 0);
  Isocurve one;
  one.points.resize(1, 3);
  one.points << 1, 2, 3;
  const Eigen::MatrixX3d r = resample_isocurve(one, 3);
  ASSERT_EQ(r.rows(), 3);
  EXPECT_EQ(r.row(2), one.points.row(0));
  EXPECT_THROW(resample_isocurve(crowded_square(4), 0), InvalidInput);
}

}  // namespace
}  // namespace hskel
