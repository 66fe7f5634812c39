// sublevel_areas against closed-form areas: a linear field on a flat square (exact on any triangulation) and
// geodesic caps of a sphere (2 pi R^2 (1 - cos(r / R))), whose answer must not depend on the meshing.
#include "hskel/geometry/sublevel_areas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hskel/core/error.h"
#include "hskel/geometry/mass_matrix.h"
#include "test_support.h"

namespace hskel {
namespace {

// The unit square as an n x n grid, each cell split along a random diagonal, interior vertices jittered.
Mesh jittered_square(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3 / n, 0.3 / n);
  Eigen::MatrixX3d V((n + 1) * (n + 1), 3);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      V.row(i * (n + 1) + j) << static_cast<double>(i) / n + (inner ? jitter(rng) : 0.0),
          static_cast<double>(j) / n + (inner ? jitter(rng) : 0.0), 0.0;
    }
  Eigen::MatrixX3i F(2 * n * n, 3);
  int f = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + n + 1, c = b + 1, d = a + 1;
      if (rng() % 2)
        F.row(f++) << a, b, c, F.row(f++) << a, c, d;
      else
        F.row(f++) << a, b, d, F.row(f++) << b, c, d;
    }
  return Mesh(V, F);
}

TEST(SublevelAreas, LinearFieldsOnAFlatSquareGiveTheExactArea) {
  const Mesh m = jittered_square(17, 3);
  const Eigen::VectorXd A = face_areas(m);
  const Eigen::VectorXd x = m.V().col(0), xy = m.V().col(0) + m.V().col(1);
  const std::vector<double> levels{-0.1, 0.0, 0.13, 0.5, 0.77, 1.0, 1.5};
  const std::vector<double> ax = sublevel_areas(m, A, x, levels), axy = sublevel_areas(m, A, xy, levels);
  ASSERT_EQ(ax.size(), levels.size());
  for (size_t i = 0; i < levels.size(); ++i) {
    const double l = levels[i];
    EXPECT_NEAR(ax[i], std::clamp(l, 0.0, 1.0), 1e-12) << "x <= " << l;
    // x + y <= l: a corner triangle up to l = 1, then the square less one.
    const double expected = l <= 0.0 ? 0.0 : l <= 1.0 ? 0.5 * l * l : l >= 2.0 ? 1.0 : 1.0 - 0.5 * (2.0 - l) * (2.0 - l);
    EXPECT_NEAR(axy[i], expected, 1e-12) << "x + y <= " << l;
  }
}

TEST(SublevelAreas, GeodesicCapsOfASphereAgreeAcrossMeshings) {
  // The distance from the north pole, exact at the vertices (acos z), on icospheres of edge ~0.069 and ~0.035, caps
  // of 4.5-15 coarse edges. Near its source a distance is a cone, which the linear interpolant overestimates by a
  // share that falls with (edge / radius)^2; the whole areas of the vertices within the radius jump by a ring.
  const std::vector<double> radii{0.3, 0.45, 0.6, 1.0};
  std::vector<std::vector<double>> exact_areas, whole_areas;
  for (int subdivisions : {4, 5}) {
    const Mesh m = test::icosphere(subdivisions);
    const Eigen::VectorXd d = m.V().col(2).array().min(1.0).max(-1.0).acos().matrix();
    exact_areas.push_back(sublevel_areas(m, face_areas(m), d, radii));
    const Eigen::VectorXd va = vertex_areas(m);
    whole_areas.emplace_back();
    for (double r : radii) {
      double whole = 0.0;
      for (int v = 0; v < m.num_vertices(); ++v) whole += d[v] <= r ? va[v] : 0.0;
      whole_areas.back().push_back(whole);
    }
  }
  // Measured: clipped 0.84%, 0.43%, 0.29%, 0.16% under the cap on the coarse sphere, 0.22-0.04% on the fine one;
  // whole vertex areas 0.66% over, 1.72% under, 0.89% and 0.40% over (coarse), 0.92%, 1.27%, 0.32%, 0.05% (fine).
  for (size_t s = 0; s < 2; ++s) {
    double exact_error = 0.0, whole_error = 0.0;
    for (size_t i = 0; i < radii.size(); ++i) {
      const double cap = 2.0 * M_PI * (1.0 - std::cos(radii[i]));
      std::printf("%s sphere, radius %.2f: clipped %.4f, whole vertex areas %.4f of the cap\n", s ? "fine" : "coarse",
                  radii[i], exact_areas[s][i] / cap, whole_areas[s][i] / cap);
      EXPECT_NEAR(exact_areas[s][i] / cap, 1.0, 0.01) << "radius " << radii[i];
      if (i > 0) {  // below the cap and nearer it at every larger radius
        EXPECT_LT(exact_areas[s][i] / cap, 1.0);
        EXPECT_GT(exact_areas[s][i] / cap, exact_areas[s][i - 1] / cap);
      }
      exact_error += std::abs(exact_areas[s][i] / cap - 1.0);
      whole_error += std::abs(whole_areas[s][i] / cap - 1.0);
    }
    EXPECT_LT(exact_error, 0.6 * whole_error) << (s ? "fine" : "coarse") << " sphere";
  }
  for (size_t i = 0; i < radii.size(); ++i)
    EXPECT_NEAR(exact_areas[0][i] / exact_areas[1][i], 1.0, 0.007) << "two meshings, radius " << radii[i];
}

TEST(SublevelAreas, InfiniteValuesAreOutsideAndInvalidInputThrows) {
  Eigen::MatrixX3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 1, 3, 2;
  const Mesh m(V, F);
  const Eigen::VectorXd A = face_areas(m);
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd u(4);
  u << 0.0, 1.0, 1.0, inf;  // the first triangle below 1, the second (touching the infinite vertex) not
  EXPECT_NEAR(sublevel_areas(m, A, u, {1.0})[0], 0.5, 1e-12);
  EXPECT_NEAR(sublevel_areas(m, A, u, {0.5})[0], 0.125, 1e-12);
  EXPECT_TRUE(sublevel_areas(m, A, u, {}).empty());
  EXPECT_THROW(sublevel_areas(m, A, Eigen::VectorXd::Zero(3), {1.0}), InvalidInput);
  EXPECT_THROW(sublevel_areas(m, Eigen::VectorXd::Ones(1), u, {1.0}), InvalidInput);
  EXPECT_THROW(sublevel_areas(m, A, u, {std::nan("")}), InvalidInput);
  u[0] = std::nan("");
  EXPECT_THROW(sublevel_areas(m, A, u, {1.0}), InvalidInput);
  u[0] = -inf;
  EXPECT_THROW(sublevel_areas(m, A, u, {1.0}), InvalidInput);
}

}  // namespace
}  // namespace hskel
