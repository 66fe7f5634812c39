// Distance quantiles on a sphere, whose answer is known: the cap within geodesic distance theta of a pole holds
// (1 - cos theta) / 2 of the area. And the bucketed selection against a full sort, on fields with ties,
// unreachable vertices and a constant field.
#include "hskel/skeleton/pose_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/mesh/icosphere.h"

namespace hskel {
namespace {

// The definition, by a full sort: quantile i is the distance of the first vertex (in order of distance) at which
// the cumulated area reaches (i + 0.5) / n of the total, the last vertex if none does.
Eigen::VectorXd quantiles_by_sort(const PoseGeometry& g, const Eigen::VectorXd& d, int n) {
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i < d.size(); ++i)
    if (std::isfinite(d[i])) pts.emplace_back(d[i], g.ops.vertex_area[i]);
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Eigen::VectorXd q(n);
  double acc = 0.0;
  size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double target = (i + 0.5) / n * g.area;
    while (k + 1 < pts.size() && acc + pts[k].second < target) acc += pts[k++].second;
    q[i] = pts[k].first / std::sqrt(g.area);
  }
  return q;
}

TEST(DistanceQuantiles, SphereCapsHoldTheirShareOfTheArea) {
  const Mesh m = icosphere(5);
  const PoseGeometry g = pose_geometry(m);
  Eigen::Index pole = 0;
  m.V().col(2).maxCoeff(&pole);
  const Eigen::Vector3d p = m.V().row(pole).transpose().normalized();
  Eigen::VectorXd d(m.num_vertices());
  for (int i = 0; i < m.num_vertices(); ++i)
    d[i] = std::acos(std::clamp(p.dot(m.V().row(i).transpose().normalized()), -1.0, 1.0));  // exact geodesic
  const int n = 24;
  const Eigen::VectorXd q = distance_quantiles(g, d, n);
  for (int i = 0; i < n; ++i) {
    const double share = (i + 0.5) / n;
    const double theta = std::acos(1.0 - 2.0 * share);
    EXPECT_NEAR(q[i] * std::sqrt(g.area), theta, 0.02) << "quantile " << i;
  }
}

TEST(DistanceQuantiles, SameAsAFullSort) {
  const Mesh m = icosphere(4);
  const PoseGeometry g = pose_geometry(m);
  const Eigen::VectorXd from0 = g.geodesic->distance({0});
  std::vector<Eigen::VectorXd> fields{from0};
  // Ties: distances rounded to a twentieth, so many vertices share a value across bucket boundaries.
  fields.push_back(from0.unaryExpr([](double x) { return std::round(x * 20.0) / 20.0; }));
  // Unreachable vertices (+infinity, as on a component without a source) are left out.
  Eigen::VectorXd holes = from0;
  for (int i = 0; i < holes.size(); i += 7) holes[i] = std::numeric_limits<double>::infinity();
  fields.push_back(holes);
  fields.push_back(Eigen::VectorXd::Constant(m.num_vertices(), 0.25));  // one bucket
  fields.push_back(Eigen::VectorXd::Zero(m.num_vertices()));            // all at the source
  for (size_t f = 0; f < fields.size(); ++f)
    for (int n : {1, 7, 24, 200}) {
      const Eigen::VectorXd got = distance_quantiles(g, fields[f], n);
      const Eigen::VectorXd want = quantiles_by_sort(g, fields[f], n);
      ASSERT_EQ(got.size(), n);
      for (int i = 0; i < n; ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << "field " << f << ", n " << n << ", i " << i;
    }
}

TEST(DistanceQuantiles, FieldOfAnotherSizeThrows) {
  const Mesh m = icosphere(1);
  const PoseGeometry g = pose_geometry(m);
  EXPECT_THROW(distance_quantiles(g, Eigen::VectorXd::Zero(3), 4), InvalidInput);
}

}  // namespace
}  // namespace hskel
