// The area-weighted histogram of a field: exact area fractions of a linear field, the out-of-range area in
// the end bins, undefined faces left out, failure paths.
#include "hskel/signature/value_histogram.h"

#include <gtest/gtest.h>

#include <limits>

#include "hskel/core/error.h"

namespace hskel {
namespace {

// The unit square [0, 1]^2 in z = 0, n x n cells of two triangles.
Mesh square(int n) {
  Eigen::MatrixX3d V((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      V.row(j * (n + 1) + i) << static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0;
  Eigen::MatrixX3i F(2 * n * n, 3);
  int k = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      F.row(k++) << a, b, d;
      F.row(k++) << a, d, c;
    }
  return Mesh(V, F);
}

TEST(ValueHistogram, ExactFractionsOfALinearField) {
  const Mesh m = square(7);  // bin edges fall inside triangles: the clipping is exact anyway
  const Eigen::VectorXd x = m.V().col(0);
  const Eigen::VectorXd h = value_histogram(m, x, 0.0, 1.0, 5);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(h[k], 0.2, 1e-12) << k;
  // f = x + y: the area where x + y < t is t^2 / 2 for t <= 1.
  const Eigen::VectorXd s = m.V().col(0) + m.V().col(1);
  const Eigen::VectorXd g = value_histogram(m, s, 0.0, 1.0, 2);
  EXPECT_NEAR(g[0], 0.125, 1e-12);
  EXPECT_NEAR(g[1], 0.875, 1e-12);  // the area above 1 counts in the last bin
}

TEST(ValueHistogram, OutOfRangeAreaInTheEndBinsAndUndefinedFacesLeftOut) {
  const Mesh m = square(8);
  Eigen::VectorXd x = m.V().col(0);
  const Eigen::VectorXd h = value_histogram(m, x, 0.25, 0.75, 2);
  EXPECT_NEAR(h[0], 0.5, 1e-12);
  EXPECT_NEAR(h[1], 0.5, 1e-12);
  EXPECT_NEAR(h.sum(), 1.0, 1e-12);
  // The vertices with x > 0.5 undefined: only the faces of the left half count.
  for (int v = 0; v < m.num_vertices(); ++v)
    if (x[v] > 0.5) x[v] = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd left = value_histogram(m, x, 0.0, 0.5, 2);
  EXPECT_NEAR(left[0], 0.5, 1e-12);
  EXPECT_NEAR(left[1], 0.5, 1e-12);
}

TEST(ValueHistogram, FailurePaths) {
  const Mesh m = square(2);
  const Eigen::VectorXd x = m.V().col(0);
  EXPECT_THROW(value_histogram(m, x, 0.0, 1.0, 0), InvalidInput);
  EXPECT_THROW(value_histogram(m, x, 1.0, 1.0, 4), InvalidInput);
  EXPECT_THROW(value_histogram(m, Eigen::VectorXd::Zero(2), 0.0, 1.0, 4), InvalidInput);
  EXPECT_THROW(value_histogram(m, Eigen::VectorXd::Constant(m.num_vertices(), std::nan("")), 0.0, 1.0, 4),
               InvalidInput);
}

}  // namespace
}  // namespace hskel
