#include "hskel/skeleton/map_source.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hskel/core/assignment.h"
#include "hskel/core/error.h"
#include "hskel/geometry/persistent_maxima.h"

namespace hskel {
namespace {

double relative_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(b.norm(), std::numeric_limits<double>::min());
}

struct Tips {
  std::vector<int> vertex;
  std::vector<Eigen::VectorXd> distance;    // geodesic distance field from each tip
  std::vector<Eigen::VectorXd> descriptor;  // its quantiles
};

Tips compute_tips(const PoseGeometry& g, const MapSourceOptions& o) {
  const Mesh& m = *g.mesh;
  // Farthest-point samples, starting from the main component's first vertex.
  int start = 0;
  while (start < m.num_vertices() && m.vertex_component()[start] != g.component) ++start;
  std::vector<int> samples;
  Eigen::VectorXd nearest = g.geodesic->distance({start});
  Eigen::VectorXd centricity = Eigen::VectorXd::Zero(m.num_vertices());
  for (int s = 0; s < o.farthest_samples; ++s) {
    int far = start;
    double best = -1.0;
    for (int i = 0; i < m.num_vertices(); ++i)
      if (m.vertex_component()[i] == g.component && std::isfinite(nearest[i]) && nearest[i] > best)
        best = nearest[i], far = i;
    samples.push_back(far);
    const Eigen::VectorXd d = g.geodesic->distance({far});
    centricity += d;
    nearest = nearest.cwiseMin(d);
  }
  Tips t;
  for (const auto& mx : persistent_maxima(m, centricity, g.component, o.tip_persistence)) {
    t.vertex.push_back(mx.vertex);
    t.distance.push_back(g.geodesic->distance({mx.vertex}));
    t.descriptor.push_back(distance_quantiles(g, t.distance.back(), o.quantiles));
  }
  return t;
}

}  // namespace

bool MapSourceOptions::is_valid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (farthest_samples < 1 || farthest_samples > 64) return fail("farthest_samples must be in [1, 64]");
  if (!(tip_persistence >= 0.0 && tip_persistence < 1.0)) return fail("tip_persistence must be in [0, 1)");
  if (quantiles < 2) return fail("quantiles must be >= 2");
  if (!(pair_tolerance >= 0.0)) return fail("pair_tolerance must be >= 0");
  if (!(head_radius > 0.0)) return fail("head_radius must be > 0");
  return true;
}

std::vector<int> surface_tips(const PoseGeometry& g, const MapSourceOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("map source options: " + why);
  return compute_tips(g, options).vertex;
}

SourceMatch map_source(const PoseGeometry& ref, int source, const PoseGeometry& pose, const MapSourceOptions& o) {
  std::string why;
  if (!o.is_valid(&why)) throw InvalidInput("map source options: " + why);
  if (source < 0 || source >= ref.mesh->num_vertices())
    throw InvalidInput("map_source: source vertex " + std::to_string(source) + " is out of range");
  if (same_connectivity(*ref.mesh, *pose.mesh)) return {source, 0.0, "identical-connectivity"};

  const Tips rt = compute_tips(ref, o), pt = compute_tips(pose, o);
  if (pt.vertex.empty() || rt.vertex.empty()) throw InvalidInput("map_source: a pose has no protrusion tip");
  const Eigen::VectorXd ds = ref.geodesic->distance({source});
  const Eigen::VectorXd Ds = distance_quantiles(ref, ds, o.quantiles);

  // Reference tips matched to pose tips by descriptor (mirror twins may swap: harmless, the distances
  // from a source on the symmetry plane to two mirror tips are equal).
  const bool ref_rows = rt.vertex.size() <= pt.vertex.size();
  const int nr = static_cast<int>(ref_rows ? rt.vertex.size() : pt.vertex.size());
  const int nc = static_cast<int>(ref_rows ? pt.vertex.size() : rt.vertex.size());
  Eigen::MatrixXd cost(nr, nc);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nc; ++j)
      cost(i, j) = ref_rows ? relative_error(pt.descriptor[j], rt.descriptor[i])
                            : relative_error(pt.descriptor[i], rt.descriptor[j]);
  const std::vector<int> a = min_cost_assignment(cost);
  std::vector<std::pair<int, int>> pairs;  // (ref tip, pose tip)
  for (int i = 0; i < nr; ++i)
    if (a[i] >= 0) pairs.emplace_back(ref_rows ? i : a[i], ref_rows ? a[i] : i);

  // The pose tip whose descriptor is nearest the source's: the search starts there.
  int start_tip = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < pt.vertex.size(); ++j) {
    const double e = relative_error(pt.descriptor[j], Ds);
    if (e < best) best = e, start_tip = static_cast<int>(j);
  }
  const double scale = std::sqrt(ref.area), pscale = std::sqrt(pose.area);
  // A source on a tip (the usual nose) maps to the pose tip whose descriptor matches that tip's: tips are
  // the best-localised points of a shape, and the trilateration below would only blur them.
  int ref_tip = -1;
  double ref_tip_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < rt.vertex.size(); ++i)
    if (ds[rt.vertex[i]] < ref_tip_d) ref_tip_d = ds[rt.vertex[i]], ref_tip = static_cast<int>(i);
  if (ref_tip >= 0 && ref_tip_d <= o.tip_snap * scale) {
    int tip = 0;
    double e_best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < pt.vertex.size(); ++j) {
      const double e = relative_error(pt.descriptor[j], rt.descriptor[ref_tip]);
      if (e < e_best) e_best = e, tip = static_cast<int>(j);
    }
    return {pt.vertex[tip], relative_error(pt.descriptor[tip], Ds), "descriptor"};
  }
  // Trilateration near that tip: minimise sum over matched tips of (d_pose(x, t'_j) - d_ref(s, t_j))^2.
  const Eigen::VectorXd& from_start = pt.distance[start_tip];
  double radius = 0.25 * pscale;
  for (const auto& [ri, pj] : pairs)
    if (pj == start_tip) radius = std::max(radius, 2.0 * ds[rt.vertex[ri]] / scale * pscale);
  int vertex = pt.vertex[start_tip];
  double best_fit = std::numeric_limits<double>::infinity();
  for (int x = 0; x < pose.mesh->num_vertices(); ++x) {
    if (!(from_start[x] <= radius)) continue;
    double fit = 0.0;
    for (const auto& [ri, pj] : pairs) {
      const double r = pt.distance[pj][x] / pscale - ds[rt.vertex[ri]] / scale;
      fit += r * r;
    }
    if (fit < best_fit) best_fit = fit, vertex = x;
  }
  const Eigen::VectorXd Dx = distance_quantiles(pose, pose.geodesic->distance({vertex}), o.quantiles);
  return {vertex, relative_error(Dx, Ds), "descriptor"};
}

AutoSource choose_source(const PoseGeometry& g, const MapSourceOptions& o) {
  std::string why;
  if (!o.is_valid(&why)) throw InvalidInput("map source options: " + why);
  const Tips t = compute_tips(g, o);
  if (t.vertex.empty()) throw InvalidInput("choose_source: the shape has no protrusion tip");
  const int n = static_cast<int>(t.vertex.size());
  std::vector<int> unpaired;
  for (int i = 0; i < n; ++i) {
    bool paired = false;
    for (int j = 0; j < n; ++j)
      if (j != i && relative_error(t.descriptor[i], t.descriptor[j]) < o.pair_tolerance) paired = true;
    if (!paired) unpaired.push_back(i);
  }
  if (unpaired.empty())
    return {t.vertex[0], "every tip has a mirror twin; took the tip of highest centricity (vertex " +
                             std::to_string(t.vertex[0]) + ")"};
  const double r = o.head_radius * std::sqrt(g.area);
  int best = unpaired[0];
  double best_area = -1.0;
  for (int i : unpaired) {
    double a = 0.0;
    for (int v = 0; v < g.mesh->num_vertices(); ++v)
      if (t.distance[i][v] <= r) a += g.ops.vertex_area[v];
    if (a > best_area) best_area = a, best = i;
  }
  return {t.vertex[best], "vertex " + std::to_string(t.vertex[best]) + " is the bulkiest of " +
                              std::to_string(unpaired.size()) + " protrusion tips without a mirror twin (of " +
                              std::to_string(n) + " tips)"};
}

}  // namespace hskel
