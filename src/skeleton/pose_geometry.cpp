#include "hskel/skeleton/pose_geometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/geometry/mass_matrix.h"

namespace hskel {

PoseGeometry pose_geometry(const Mesh& mesh, const HeatGeodesicOptions& options) {
  PoseGeometry g;
  g.mesh = &mesh;
  g.ops = mesh_operators(mesh);
  g.geodesic = std::make_unique<HeatGeodesicSolver>(mesh, g.ops.triangulation, g.ops.L, g.ops.vertex_area, options,
                                                    &g.ops.elimination_order);
  g.face_area = face_areas(mesh);
  g.component = 0;
  for (int i = 0; i < mesh.num_vertices(); ++i)
    if (mesh.vertex_component()[i] == g.component) g.area += g.ops.vertex_area[i];
  return g;
}

bool same_connectivity(const Mesh& a, const Mesh& b) {
  return a.num_vertices() == b.num_vertices() && a.num_faces() == b.num_faces() && a.F() == b.F();
}

Eigen::VectorXd distance_quantiles(const PoseGeometry& g, const Eigen::VectorXd& d, int n) {
  const Mesh& m = *g.mesh;
  if (d.size() != m.num_vertices()) throw InvalidInput("distance_quantiles: field size != vertex count");
  // Quantile i is the distance of the first vertex, in order of distance, at which the cumulated area reaches
  // (i + 0.5) / n of the total (the last vertex if none does). This runs for every point whose shape the source
  // mapping scores, so the vertices are not sorted: they are bucketed by distance (a counting sort into ~8 per
  // bucket), and only the bucket holding a quantile is sorted. Same answer as a full sort (up to the summation
  // order of the areas), in linear time.
  std::vector<std::pair<double, double>> pts;  // (distance, area)
  pts.reserve(m.num_vertices());
  double dmax = 0.0;
  for (int i = 0; i < m.num_vertices(); ++i)
    if (m.vertex_component()[i] == g.component && std::isfinite(d[i])) {
      pts.emplace_back(d[i], g.ops.vertex_area[i]);
      dmax = std::max(dmax, d[i]);
    }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  if (pts.empty()) return q;
  const double total = g.area, scale = std::sqrt(g.area);
  const int buckets = static_cast<int>(pts.size() / 8) + 1;
  auto bucket = [&](double x) {
    return dmax > 0.0 ? std::clamp(static_cast<int>(x / dmax * buckets), 0, buckets - 1) : 0;
  };
  std::vector<int> start(buckets + 1, 0);
  std::vector<double> bucket_area(buckets, 0.0);
  for (const auto& [x, a] : pts) {
    const int b = bucket(x);
    ++start[b + 1];
    bucket_area[b] += a;
  }
  for (int b = 0; b < buckets; ++b) start[b + 1] += start[b];
  std::vector<std::pair<double, double>> sorted(pts.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const auto& pt : pts) sorted[fill[bucket(pt.first)]++] = pt;
  }
  std::vector<bool> bucket_sorted(buckets, false);
  double acc = 0.0;  // area of the buckets before b
  int b = 0;
  for (int i = 0; i < n; ++i) {
    const double target = (i + 0.5) / n * total;
    while (b + 1 < buckets && acc + bucket_area[b] < target) acc += bucket_area[b++];
    if (!bucket_sorted[b]) {
      std::sort(sorted.begin() + start[b], sorted.begin() + start[b + 1],
                [](const auto& x, const auto& y) { return x.first < y.first; });
      bucket_sorted[b] = true;
    }
    // Within the bucket as the full walk would: stop at the first vertex whose cumulated area reaches the target.
    double within = acc;
    int k = start[b];
    while (k + 1 < start[b + 1] && within + sorted[k].second < target) within += sorted[k++].second;
    q[i] = sorted[k].first / scale;  // b is never empty: the first bucket reaching the target adds area, and the
                                     // last bucket (the fallback) holds the farthest vertex
  }
  return q;
}

}  // namespace hskel
