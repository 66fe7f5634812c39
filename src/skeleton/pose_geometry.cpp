#include "hskel/skeleton/pose_geometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {

PoseGeometry pose_geometry(const Mesh& mesh, const HeatGeodesicOptions& options) {
  PoseGeometry g;
  g.mesh = &mesh;
  g.ops = mesh_operators(mesh);
  g.geodesic = std::make_unique<HeatGeodesicSolver>(mesh, g.ops.triangulation, g.ops.L, g.ops.vertex_area, options);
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
  // (distance, area) pairs sorted by distance: sorting the pairs themselves, not indices into d, is about half
  // the time (this runs for every point whose shape the source mapping scores).
  std::vector<std::pair<double, double>> pts;
  pts.reserve(m.num_vertices());
  for (int i = 0; i < m.num_vertices(); ++i)
    if (m.vertex_component()[i] == g.component && std::isfinite(d[i])) pts.emplace_back(d[i], g.ops.vertex_area[i]);
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Eigen::VectorXd q(n);
  const double total = g.area, scale = std::sqrt(g.area);
  double acc = 0.0;
  size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double target = (i + 0.5) / n * total;
    while (k + 1 < pts.size() && acc + pts[k].second < target) acc += pts[k++].second;
    q[i] = pts.empty() ? 0.0 : pts[k].first / scale;
  }
  return q;
}

}  // namespace hskel
