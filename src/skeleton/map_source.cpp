#include "hskel/skeleton/map_source.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <sstream>

#include "hskel/core/error.h"
#include "hskel/geometry/persistent_maxima.h"
#include "hskel/geometry/sublevel_areas.h"

namespace hskel {

const char* to_string(SourceMethod method) {
  switch (method) {
    case SourceMethod::given:
      return "given";
    case SourceMethod::automatic:
      return "automatic";
    case SourceMethod::identical_connectivity:
      return "identical-connectivity";
    case SourceMethod::descriptor:
      return "descriptor";
    case SourceMethod::descriptor_other_side:
      return "descriptor, other side";
    case SourceMethod::descriptor_mapped_again:
      return "descriptor, mapped again";
  }
  return "unknown";
}
namespace {

double relative_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(b.norm(), std::numeric_limits<double>::min());
}

// What tells one surface point from another, whatever the triangulation: its distance descriptor and its bulk
// (area within each of bulk_radii x head_radius x sqrt(area), over the area; head_bulk at head_radius
// itself). The areas are exact for the distance's linear interpolant: summed over whole vertex areas they are
// quantised at the edge length, and two remeshings of one nose tip then differ enough for a flatter point of
// the muzzle to win. At two radii alone the top of a lowered head scores like the nose; the area's growth
// over several radii tells them apart (measured: docs/tuning-log.md).
struct PointShape {
  Eigen::VectorXd descriptor;
  std::vector<double> bulk;
  double head_bulk = 0.0;
};

PointShape point_shape(const PoseGeometry& g, const Eigen::VectorXd& distance, const MapSourceOptions& o) {
  PointShape p;
  p.descriptor = distance_quantiles(g, distance, o.quantiles);
  const double r = o.head_radius * std::sqrt(g.area);
  std::vector<double> levels;
  for (double f : o.bulk_radii) levels.push_back(f * r);
  levels.push_back(r);
  std::vector<double> areas = sublevel_areas(*g.mesh, g.face_area, distance, levels);
  for (double& a : areas) a /= g.area;
  p.head_bulk = areas.back();
  areas.pop_back();
  p.bulk = std::move(areas);
  return p;
}

// Dissimilarity of a point's shape to a reference point's: the descriptor's relative error plus the
// log-ratios of the bulks.
double shape_cost(const PointShape& p, const PointShape& ref) {
  double cost = relative_error(p.descriptor, ref.descriptor);
  for (size_t i = 0; i < p.bulk.size() && i < ref.bulk.size(); ++i)
    cost += std::abs(std::log(std::max(p.bulk[i], 1e-12) / std::max(ref.bulk[i], 1e-12)));
  return cost;
}

// The vertex of `pool` whose shape is nearest the source's, among up to `samples` of them picked by farthest
// points (Euclidean) from `from` (itself no sample), each more than `spacing` from `from` and the samples
// before it.
struct ShapeSample {
  int vertex = -1;
  double cost = std::numeric_limits<double>::infinity();
  PointShape shape;
  Eigen::VectorXd distance;  // geodesic distance from the vertex
};

ShapeSample best_shape_sample(const PoseGeometry& pose, const std::vector<int>& pool, int from, int samples,
                              double spacing, const PointShape& source_shape, const MapSourceOptions& o) {
  const Mesh& m = *pose.mesh;
  std::vector<double> nearest(pool.size());  // squared distance to `from` and the samples so far
  for (size_t i = 0; i < pool.size(); ++i) nearest[i] = (m.V().row(pool[i]) - m.V().row(from)).squaredNorm();
  ShapeSample best;
  for (int n = 0; n < samples && !pool.empty(); ++n) {
    const size_t far =
        static_cast<size_t>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    if (!(nearest[far] > spacing * spacing)) break;
    const int x = pool[far];
    for (size_t i = 0; i < pool.size(); ++i)
      nearest[i] = std::min(nearest[i], (m.V().row(pool[i]) - m.V().row(x)).squaredNorm());
    Eigen::VectorXd dx = pose.geodesic->distance({x});
    PointShape sx = point_shape(pose, dx, o);
    const double c = shape_cost(sx, source_shape);
    if (c < best.cost)
      best.cost = c, best.vertex = x, best.shape = std::move(sx), best.distance = std::move(dx);
  }
  return best;
}

struct Tips {
  std::vector<int> vertex;
  std::vector<Eigen::VectorXd> distance;  // geodesic distance field from each tip
  std::vector<PointShape> shape;      // its descriptor and bulk (the fine bulk tells an ear from a muzzle)
  std::vector<double> persistence;    // of the tip as a maximum of the centricity, relative
  std::vector<double> mean_distance;  // area-weighted mean geodesic distance from the tip / sqrt(area)
};

Tips compute_tips(const PoseGeometry& g, const MapSourceOptions& o, int farthest_samples) {
  const Mesh& m = *g.mesh;
  // Farthest-point samples. The first is the point farthest from the main component's vertex nearest its
  // area-weighted centroid: a point of the surface, not of its numbering, so that relabelling the vertices
  // changes nothing.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double weight = 0.0;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.vertex_component()[v] == g.component)
      centroid += g.ops.vertex_area[v] * m.V().row(v).transpose(), weight += g.ops.vertex_area[v];
  if (weight > 0.0) centroid /= weight;
  int start = -1;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.vertex_component()[v] == g.component &&
        (start < 0 || (m.V().row(v).transpose() - centroid).squaredNorm() <
                          (m.V().row(start).transpose() - centroid).squaredNorm()))
      start = v;
  if (start < 0) start = 0;
  std::vector<int> samples;
  Eigen::VectorXd nearest = g.geodesic->distance({start});
  Eigen::VectorXd centricity = Eigen::VectorXd::Zero(m.num_vertices());
  for (int s = 0; s < farthest_samples; ++s) {
    int far = start;
    double best = -1.0;
    for (int i = 0; i < m.num_vertices(); ++i)
      if (m.vertex_component()[i] == g.component && std::isfinite(nearest[i]) && nearest[i] > best)
        best = nearest[i], far = i;
    samples.push_back(far);
    const Eigen::VectorXd d = g.geodesic->distance({far});
    centricity += d;
    nearest = s == 0 ? d : Eigen::VectorXd(nearest.cwiseMin(d));  // the start only picks the first sample
  }
  Tips t;
  for (const auto& mx : persistent_maxima(m, centricity, g.component, o.tip_persistence)) {
    t.vertex.push_back(mx.vertex);
    t.persistence.push_back(mx.persistence);
    t.distance.push_back(g.geodesic->distance({mx.vertex}));
    t.shape.push_back(point_shape(g, t.distance.back(), o));
    double mean = 0.0;
    for (int v = 0; v < m.num_vertices(); ++v)
      if (std::isfinite(t.distance.back()[v])) mean += t.distance.back()[v] * g.ops.vertex_area[v];
    t.mean_distance.push_back(mean / (g.area * std::sqrt(g.area)));
  }
  return t;
}

// The tips that are no nearer than `radius` (geodesic) to a more persistent one: one protrusion, one tip. Two
// tips of one protrusion (a horse's upper and lower lip) look alike and would be taken for mirror twins.
Tips cluster_tips(Tips t, double radius) {
  const int n = static_cast<int>(t.vertex.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return t.persistence[a] > t.persistence[b]; });
  std::vector<bool> keep(n, true);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < a && keep[order[a]]; ++b)
      if (keep[order[b]] && t.distance[order[b]][t.vertex[order[a]]] < radius) keep[order[a]] = false;
  Tips out;
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    out.vertex.push_back(t.vertex[i]);
    out.distance.push_back(std::move(t.distance[i]));
    out.shape.push_back(std::move(t.shape[i]));
    out.persistence.push_back(t.persistence[i]);
    out.mean_distance.push_back(t.mean_distance[i]);
  }
  return out;
}

// Reference tips matched one-to-one to pose tips (the smaller set fully matched) by the geodesic distances
// between tips, an isometry invariant that a per-tip descriptor lacks: a horse's nose and hind hooves have
// near-identical distance distributions to the rest of the body (the quantile descriptor alone sends the nose
// to a hoof), but the nose is far from all four hooves and a hoof is near the other hooves. Minimises, over
// one-to-one maps, the sum over matched pairs (i, i') of the truncated relative difference of d_ref(i, i') /
// sqrt(A_ref) and d_pose(j, j') / sqrt(A_pose), plus per matched tip its descriptor error and the log-ratios
// of its bulk at two radii (a muzzle is bulkier than a hoof or an ear), by exhaustive depth-first search with
// bound (the tip sets are small: at most kMaxTips per side are considered, highest centricity first). Mirror
// twins (left and right feet) may swap; harmless here: a source on the symmetry plane is equally far from
// both. Hand-written: a small quadratic assignment, which no available library solves.
constexpr int kMaxTips = 9;

// A shape cost this much lower than the current vertex's moves the source (see the refinement below); in the
// tip snap, a tip wins unless its cost is this much higher (its reciprocal).
constexpr double kClearlyBetter = 0.8;

std::vector<std::pair<int, int>> match_tips(const Tips& rt, double ref_area, const Tips& pt,
                                            double pose_area) {
  const bool ref_rows = rt.vertex.size() <= pt.vertex.size();
  const Tips& A = ref_rows ? rt : pt;  // the smaller set, matched fully
  const Tips& B = ref_rows ? pt : rt;
  const double sa = std::sqrt(ref_rows ? ref_area : pose_area),
               sb = std::sqrt(ref_rows ? pose_area : ref_area);
  const int na = std::min<int>(static_cast<int>(A.vertex.size()), kMaxTips);
  const int nb = std::min<int>(static_cast<int>(B.vertex.size()), kMaxTips);
  Eigen::MatrixXd da(na, na), db(nb, nb), unary(na, nb);
  for (int i = 0; i < na; ++i)
    for (int k = 0; k < na; ++k) da(i, k) = A.distance[i][A.vertex[k]] / sa;
  for (int j = 0; j < nb; ++j)
    for (int k = 0; k < nb; ++k) db(j, k) = B.distance[j][B.vertex[k]] / sb;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) unary(i, j) = shape_cost(B.shape[j], A.shape[i]);
  // Relative difference, truncated: bending a thick limb changes tip-to-tip geodesics in proportion to their
  // length (a horse lowering its head shortens its nose-to-front-hoof ones), which a relative cost tolerates;
  // the truncation keeps one badly distorted pair from outweighing the rest.
  auto pair_cost = [](double a, double b) {
    return 2.0 * std::min(0.5, std::abs(a - b) / std::max({a, b, 1e-12}));
  };
  std::vector<int> current(na, -1), best_map(na, -1);
  std::vector<char> used(nb, 0);
  double best = std::numeric_limits<double>::infinity();
  // Depth-first: assign A's tips in order; the cost of a partial map only grows, so it bounds the search.
  std::function<void(int, double)> search = [&](int i, double cost) {
    if (cost >= best) return;
    if (i == na) {
      best = cost, best_map = current;
      return;
    }
    for (int j = 0; j < nb; ++j) {
      if (used[j]) continue;
      double c = cost + unary(i, j);
      for (int k = 0; k < i; ++k) c += pair_cost(da(i, k), db(j, current[k]));
      used[j] = 1, current[i] = j;
      search(i + 1, c);
      used[j] = 0, current[i] = -1;
    }
  };
  search(0, 0.0);
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < na; ++i)
    if (best_map[i] >= 0) pairs.emplace_back(ref_rows ? i : best_map[i], ref_rows ? best_map[i] : i);
  return pairs;
}

// The local refinement of a mapped source by shape, in place (SourceMapper::map's last step before the tip
// snap).
void refine_by_shape(const PoseGeometry& pose, const PointShape& source_shape, const MapSourceOptions& o,
                     int& vertex, PointShape& shape, Eigen::VectorXd& dist, double& cost) {
  const Mesh& pm = *pose.mesh;
  double radius = o.refine_radius * std::sqrt(pose.area);
  for (int round = 0; round < 2 && o.refine_samples > 0; ++round, radius /= 3.0) {
    std::vector<int> ball;
    for (int x = 0; x < pm.num_vertices(); ++x)
      if (dist[x] < radius && x != vertex) ball.push_back(x);
    // The vertex itself is the first sample.
    ShapeSample best = best_shape_sample(pose, ball, vertex, o.refine_samples - 1, 0.0, source_shape, o);
    // Only a clearly better shape (20% lower cost) moves the source at first: on a round head top every
    // nearby vertex scores about the same, and the best of them is noise (measured: docs/tuning-log.md).
    if (!(best.cost < (round == 0 ? kClearlyBetter : 1.0) * cost)) break;
    vertex = best.vertex, shape = std::move(best.shape), dist = std::move(best.distance), cost = best.cost;
  }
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
  if (!(pair_bulk_tolerance >= 0.0)) return fail("pair_bulk_tolerance must be >= 0");
  if (retry_samples < 1 || retry_samples > 64) return fail("retry_samples must be in [1, 64]");
  if (!(midline_tolerance > 0.0)) return fail("midline_tolerance must be > 0");
  if (!(tip_cluster_radius >= 0.0 && std::isfinite(tip_cluster_radius)))
    return fail("tip_cluster_radius must be finite and >= 0");
  if (!(end_radius >= 0.0 && std::isfinite(end_radius))) return fail("end_radius must be finite and >= 0");
  for (double f : bulk_radii)
    if (!(f > 0.0 && std::isfinite(f))) return fail("bulk_radii must be finite and > 0");
  if (refine_samples < 0 || refine_samples > 1000) return fail("refine_samples must be in [0, 1000]");
  if (!(refine_radius > 0.0)) return fail("refine_radius must be > 0");
  if (candidate_samples < 0 || candidate_samples > 1000)
    return fail("candidate_samples must be in [0, 1000]");
  if (!(candidate_fit_ratio >= 1.0)) return fail("candidate_fit_ratio must be >= 1");
  return true;
}

std::vector<int> surface_tips(const PoseGeometry& g, const MapSourceOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("map source options: " + why);
  return compute_tips(g, options, options.farthest_samples).vertex;
}

// What a SourceMapper computes once: the reference's tips and the source's distances and descriptor.
struct SourceMapper::Reference {
  const PoseGeometry* geometry = nullptr;
  int source = -1;
  MapSourceOptions options;
  Tips tips;
  Eigen::VectorXd ds;  // geodesic distance from the source
  PointShape shape;    // the source's descriptor and bulk
  std::once_flag computed;
};

SourceMapper::SourceMapper(const PoseGeometry& ref, int source, const MapSourceOptions& o) {
  std::string why;
  if (!o.is_valid(&why)) throw InvalidInput("map source options: " + why);
  if (source < 0 || source >= ref.mesh->num_vertices())
    throw InvalidInput("map_source: source vertex " + std::to_string(source) + " is out of range");
  auto r = std::make_shared<Reference>();
  r->geometry = &ref;
  r->source = source;
  r->options = o;
  ref_ = r;
}

// The reference's side is computed on first use (a set whose poses all share the reference's connectivity
// never needs it) and once for all poses; map() may be called from several threads.
const SourceMapper::Reference& SourceMapper::reference() const {
  std::call_once(ref_->computed, [&] {
    Reference& r = *ref_;
    const PoseGeometry& ref = *r.geometry;
    r.tips = cluster_tips(compute_tips(ref, r.options, r.options.farthest_samples),
                          r.options.tip_cluster_radius * std::sqrt(ref.area));
    r.ds = ref.geodesic->distance({r.source});
    r.shape = point_shape(ref, r.ds, r.options);
  });
  return *ref_;
}

SourceMatch SourceMapper::map(const PoseGeometry& pose) const {
  const PoseGeometry& ref = *ref_->geometry;
  const int source = ref_->source;
  const MapSourceOptions& o = ref_->options;
  if (same_connectivity(*ref.mesh, *pose.mesh)) return {source, 0.0, SourceMethod::identical_connectivity};
  const Reference& computed = reference();
  const Tips& rt = computed.tips;
  const Eigen::VectorXd& ds = computed.ds;
  const PointShape& source_shape = computed.shape;
  const Tips pt =
      cluster_tips(compute_tips(pose, o, o.farthest_samples), o.tip_cluster_radius * std::sqrt(pose.area));
  if (pt.vertex.empty() || rt.vertex.empty()) throw InvalidInput("map_source: a pose has no protrusion tip");

  const std::vector<std::pair<int, int>> pairs =
      match_tips(rt, ref.area, pt, pose.area);  // (ref tip, pose tip)
  const double scale = std::sqrt(ref.area), pscale = std::sqrt(pose.area);
  // Trilateration: the pose vertex x minimising sum over matched tips j of ((d_pose(x, t'_j) - d_ref(s, t_j))
  // / d_ref(s, t_j))^2 (distances over sqrt(area)). Tips near the source are left out of the anchors: which
  // head tip a pose detects (the nose, an ear) varies with the triangulation, so their match is the least
  // reliable (snapping the nose to its matched tip often lands on an ear), while the distances to the far
  // tips (feet, tail) pin the source down. The residuals are relative because bending changes a geodesic in
  // proportion to its length: with absolute ones, the changes of a cat's far feet and tail moved the nose of
  // a sitting or curled pose onto the top of its head, where the nearer ear tells the two apart (measured:
  // docs/tuning-log.md).
  std::vector<std::pair<int, int>> anchors;
  for (const auto& [ri, pj] : pairs)
    if (ds[rt.vertex[ri]] > o.head_radius * scale) anchors.emplace_back(ri, pj);
  if (anchors.size() < 2) anchors = pairs;
  const Mesh& pm = *pose.mesh;
  // Trimmed least squares: of n >= 4 anchors the worst residuals are dropped, so that the limbs whose bending
  // changed their distance most cannot pull the source away (a horse lowering its head shortens its
  // nose-to-front-hoof geodesics). Dropping (n - 1) / 2 of them (one of 4, three of 7) can also let a wrong
  // point that fits the few anchors left win: a cat's nose went beside an ear whose distance was dropped, a
  // point that fits some anchors exactly and misses the others widely, while every residual at the nose is
  // small. So the best vertices with (n - 1) / 3 and with no residual dropped are hypotheses too; one more
  // than refine_radius from the first replaces it if its shape (descriptor and bulk) is nearer the source's.
  // Nearer ones are left to the refinement below (letting them compete too moved sources that were right and
  // made the joints less invariant to the triangulation). Measured: docs/tuning-log.md.
  const int n_anchors = static_cast<int>(anchors.size());
  std::vector<int> drops{n_anchors >= 4 ? (n_anchors - 1) / 2 : 0};
  for (int d : {n_anchors >= 4 ? (n_anchors - 1) / 3 : 0, 0})
    if (std::find(drops.begin(), drops.end(), d) == drops.end()) drops.push_back(d);
  std::vector<int> hypothesis(drops.size(), -1);
  std::vector<double> best_fit(drops.size(), std::numeric_limits<double>::infinity());
  std::vector<double> r2(anchors.size());
  std::vector<double> fit_all(pm.num_vertices(),
                              std::numeric_limits<double>::infinity());  // of the first hypothesis
  for (int x = 0; x < pm.num_vertices(); ++x) {
    if (pm.vertex_component()[x] != pose.component) continue;
    for (size_t a = 0; a < anchors.size(); ++a) {
      const auto& [ri, pj] = anchors[a];
      const double d_ref = ds[rt.vertex[ri]] / scale;  // at least head_radius, but for a fallback anchor
      const double r = (pt.distance[pj][x] / pscale - d_ref) / std::max(d_ref, o.head_radius);
      r2[a] = r * r;
    }
    std::sort(r2.begin(), r2.end());
    for (size_t h = 0; h < drops.size(); ++h) {
      double fit = 0.0;
      for (size_t a = 0; a + drops[h] < r2.size(); ++a) fit += r2[a];
      if (fit < best_fit[h]) best_fit[h] = fit, hypothesis[h] = x;
      if (h == 0) fit_all[x] = fit;
    }
  }
  if (hypothesis[0] < 0) throw InvalidInput("map_source: the pose's main component has no vertex");
  int vertex = hypothesis[0];
  Eigen::VectorXd dist = pose.geodesic->distance({vertex});  // from `vertex`, kept for the refinement
  PointShape shape = point_shape(pose, dist, o);
  double cost = shape_cost(shape, source_shape);
  const Eigen::VectorXd d0 = dist;
  for (size_t h = 1; h < hypothesis.size(); ++h) {
    if (!(d0[hypothesis[h]] > o.refine_radius * pscale)) continue;
    Eigen::VectorXd dh = pose.geodesic->distance({hypothesis[h]});
    PointShape sh = point_shape(pose, dh, o);
    const double c = shape_cost(sh, source_shape);
    if (c < cost) cost = c, vertex = hypothesis[h], shape = std::move(sh), dist = std::move(dh);
  }
  // Candidates elsewhere: the trilateration's residuals can be nearly as small at other places (the back of a
  // round head, the other side of a muzzle) as at the source, and its minimum can sit at the wrong one. The
  // vertices whose fit is within candidate_fit_ratio of the best are sampled by farthest points,
  // refine_radius apart and at least that far from the best fit, up to candidate_samples; the sample of
  // nearest shape replaces the vertex if its shape is clearly nearer (20% lower cost) the source's. Samples
  // without a spacing fixed fewer poses and broke others (measured: docs/tuning-log.md).
  if (o.candidate_samples > 0) {
    std::vector<int> candidates;
    for (int x = 0; x < pm.num_vertices(); ++x)
      if (fit_all[x] <= o.candidate_fit_ratio * best_fit[0]) candidates.push_back(x);
    ShapeSample best = best_shape_sample(pose, candidates, hypothesis[0], o.candidate_samples,
                                         o.refine_radius * pscale, source_shape, o);
    if (best.vertex >= 0 && best.cost < kClearlyBetter * cost && dist[best.vertex] > o.refine_radius * pscale)
      vertex = best.vertex, shape = std::move(best.shape), dist = std::move(best.distance), cost = best.cost;
  }
  // Local refinement by shape: the trilateration's distances change with the pose (a bent neck shortens the
  // head's geodesics to the hands), so the source lands a few local radii off. Within refine_radius of it,
  // refine_samples vertices spread by farthest-point sampling are scored by their shape (descriptor and bulk)
  // against the source's, then again within a third of the radius around the best (refine_by_shape).
  refine_by_shape(pose, source_shape, o, vertex, shape, dist, cost);
  // A source on a tip (the usual nose) snaps to a pose tip: tips are the best-localised points of a shape.
  // Every pose tip competes, and the one whose shape (descriptor and bulk) is nearest the source's wins
  // unless its cost is clearly higher (by a quarter, the reciprocal of kClearlyBetter) than the vertex found
  // so far, which then stays. The trilateration can stop between a nose and an ear (a wolf raising its head,
  // a Fox's ear), where the nearest tip is the ear; a pose that detects no nose tip matches an ear to it, so
  // the matched tip alone is not trusted either. When the pose's tips are matched wrongly (a lion turning its
  // head), the trilateration fits the wrong place as well, and the true nose is a far tip whose cost can be a
  // little higher than the vertex found: hence every tip competes, with the quarter's margin (measured:
  // docs/tuning-log.md). Snapping a source that is not on a tip (the cat's nose) to any better-shaped pose
  // tip was tried: as many poses got worse as better.
  double ref_tip_d =
      std::numeric_limits<double>::infinity();  // the source's distance to the nearest reference tip
  for (int v : rt.vertex) ref_tip_d = std::min(ref_tip_d, ds[v]);
  if (ref_tip_d <= o.tip_snap * scale) {
    int tip = -1;
    double best_cost = cost / kClearlyBetter;
    for (size_t j = 0; j < pt.vertex.size(); ++j) {
      const double c = shape_cost(pt.shape[j], source_shape);
      if (c < best_cost) best_cost = c, tip = static_cast<int>(j);
    }
    if (tip >= 0) vertex = pt.vertex[tip], shape = pt.shape[tip];
  }
  return {vertex, relative_error(shape.descriptor, source_shape.descriptor), SourceMethod::descriptor};
}

SourceMatch SourceMapper::refine(const PoseGeometry& pose, int vertex) const {
  const MapSourceOptions& o = ref_->options;
  if (vertex < 0 || vertex >= pose.mesh->num_vertices())
    throw InvalidInput("SourceMapper::refine: vertex " + std::to_string(vertex) + " is out of range");
  const PointShape& source_shape = reference().shape;
  Eigen::VectorXd dist = pose.geodesic->distance({vertex});
  PointShape shape = point_shape(pose, dist, o);
  double cost = shape_cost(shape, source_shape);
  refine_by_shape(pose, source_shape, o, vertex, shape, dist, cost);
  return {vertex, relative_error(shape.descriptor, source_shape.descriptor), SourceMethod::descriptor};
}

SourceMatch map_source(const PoseGeometry& ref, int source, const PoseGeometry& pose,
                       const MapSourceOptions& o) {
  return SourceMapper(ref, source, o).map(pose);
}

namespace {

// An end of the body's axis: unpaired tips on the symmetry plane near each other.
struct AxisEnd {
  int eldest = -1, tips = 0;  // its most persistent tip, its number of tips
};

struct AxisEnds {
  Tips tips;
  std::vector<AxisEnd> ends;
};

// choose_source's candidates among the tips of a centricity of `samples` farthest-point samples.
AxisEnds axis_ends(const PoseGeometry& g, const MapSourceOptions& o, int samples) {
  AxisEnds r;
  r.tips = cluster_tips(compute_tips(g, o, samples), o.tip_cluster_radius * std::sqrt(g.area));
  const Tips& t = r.tips;
  const int n = static_cast<int>(t.vertex.size());
  // Mirror twins have near-equal distance descriptors and near-equal bulk; a cow's nose and chin have
  // near-equal descriptors but clearly different bulk.
  auto twins = [&](int i, int j) {
    return relative_error(t.shape[i].descriptor, t.shape[j].descriptor) < o.pair_tolerance &&
           std::abs(std::log(t.shape[i].head_bulk / t.shape[j].head_bulk)) < o.pair_bulk_tolerance;
  };
  std::vector<int> nearest(n, -1);  // by descriptor
  for (int i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const double e = relative_error(t.shape[i].descriptor, t.shape[j].descriptor);
      if (e < best) best = e, nearest[i] = j;
    }
  }
  auto mutual_twins = [&](int i) {
    return nearest[i] >= 0 && nearest[nearest[i]] == i && twins(i, nearest[i]);
  };
  std::vector<int> unpaired;
  for (int i = 0; i < n; ++i) {
    bool paired = false;
    for (int j = 0; j < n; ++j)
      if (j != i && twins(i, j)) paired = true;
    if (!paired) unpaired.push_back(i);
  }
  // With one tip left unpaired, a tip on the midline may have been taken for a twin: it can come within the
  // tolerance of a pair's members without being either's nearest (a remeshed wolf's nose, near its two ears,
  // which are much nearer each other; the tail, the only unpaired tip, became the source). Twins are then
  // also each other's nearest tips by descriptor.
  if (unpaired.size() == 1) {
    std::vector<int> strict;
    for (int i = 0; i < n; ++i)
      if (!mutual_twins(i)) strict.push_back(i);
    if (strict.size() >= 2) unpaired = strict;
  }
  if (unpaired.empty()) return r;
  // A tip whose twin went undetected, or whose twin's bulk a triangulation moved, is unpaired but off the
  // symmetry plane: a remeshed cow's horns, their bulks beyond pair_bulk_tolerance, were ends of its axis.
  // Geodesic distances are nearly invariant to the pose, so a tip on the plane is equally far from both
  // members of every mutual pair of twins, to a small fraction of their mean, and a horn is not (measured:
  // docs/tuning-log.md). Pairs with a member within one end's reach of the tip are left out: its local shape
  // decides those distances (a remeshed wolf's ear and lower jaw were taken for twins, and its nose was not
  // equally far from them).
  const double reach = o.end_radius * o.head_radius * std::sqrt(g.area);
  std::vector<int> midline;
  for (int i : unpaired) {
    double asymmetry = 0.0;
    for (int p = 0; p < n; ++p) {
      const int q = nearest[p];
      if (q <= p || p == i || q == i || !mutual_twins(p)) continue;
      const double dp = t.distance[i][t.vertex[p]], dq = t.distance[i][t.vertex[q]];
      if (std::min(dp, dq) < reach) continue;
      asymmetry = std::max(asymmetry, std::abs(dp - dq) / (0.5 * (dp + dq)));
    }
    if (asymmetry < o.midline_tolerance) midline.push_back(i);
  }
  if (!midline.empty()) unpaired = midline;
  // Unpaired tips near each other are one end of the body (a cow's nose and chin, one to two head radii
  // apart; two tips of a remeshed lion's head): a second tip of the head is then no other end of the axis,
  // and a head with two tips is still one end when the retry in choose_source is decided. An end is its most
  // persistent tip (its tip of lowest mean distance instead put the lion's source beside its nose on a
  // remeshed reference and not on the given one; measured: docs/tuning-log.md). Hand-written union-find over
  // a handful of tips.
  const int u = static_cast<int>(unpaired.size());
  std::vector<int> root(u);
  for (int i = 0; i < u; ++i) root[i] = i;
  std::function<int(int)> find = [&](int i) { return root[i] == i ? i : root[i] = find(root[i]); };
  for (int i = 0; i < u; ++i)
    for (int j = i + 1; j < u; ++j)
      if (t.distance[unpaired[i]][t.vertex[unpaired[j]]] < reach) root[find(i)] = find(j);
  std::vector<int> end_of(u, -1);
  for (int i = 0; i < u; ++i) {
    const int e = find(i), tip = unpaired[i];
    if (end_of[e] < 0) end_of[e] = static_cast<int>(r.ends.size()), r.ends.push_back({tip, 0});
    AxisEnd& end = r.ends[end_of[e]];
    ++end.tips;
    if (t.persistence[tip] > t.persistence[end.eldest]) end.eldest = tip;
  }
  return r;
}

}  // namespace

AutoSource choose_source(const PoseGeometry& g, const MapSourceOptions& o) {
  std::string why;
  if (!o.is_valid(&why)) throw InvalidInput("map source options: " + why);
  AxisEnds a = axis_ends(g, o, o.farthest_samples);
  if (a.tips.vertex.empty()) throw InvalidInput("choose_source: the shape has no protrusion tip");
  // A body's axis has two ends. With fewer, a tip may be hidden by the sampling: a sample on a tip lowers
  // that tip's centricity (its distance to itself is 0), and a remeshed wolf's nose, sampled first, was no
  // maximum at all; its tail was the only unpaired tip and became the source. The tips are then found again
  // with retry_samples. Not always: with more samples a horse's upper and lower lip are two look-alike tips,
  // taken for twins, and its tail was the only end; and the mapping keeps farthest_samples (more samples
  // there made the mapped sources worse; measured: docs/tuning-log.md).
  int samples = o.farthest_samples;
  if (a.ends.size() < 2 && o.retry_samples != o.farthest_samples) {
    AxisEnds b = axis_ends(g, o, o.retry_samples);
    if (b.ends.size() > a.ends.size()) a = std::move(b), samples = o.retry_samples;
  }
  const Tips& t = a.tips;
  const int n = static_cast<int>(t.vertex.size());
  if (a.ends.empty())
    return {t.vertex[0], "every tip has a mirror twin; took the tip of highest centricity (vertex " +
                             std::to_string(t.vertex[0]) + ")"};
  std::ostringstream why_this;
  why_this << std::fixed << std::setprecision(3);
  auto tips_of = [&](const AxisEnd& e) {
    why_this << " (of " << n << " tips of a centricity of " << samples << " samples";
    if (e.tips > 1)
      why_this << "; the most persistent of " << e.tips << " tips within " << o.end_radius * o.head_radius
               << " x sqrt(area) of each other";
    why_this << ")";
  };
  if (a.ends.size() == 1) {
    why_this << "vertex " << t.vertex[a.ends[0].eldest]
             << " is the only protrusion tip on the symmetry plane without a mirror twin";
    tips_of(a.ends[0]);
    return {t.vertex[a.ends[0].eldest], why_this.str()};
  }
  // The ends of the body's axis, a head and a tail, are the two ends farthest apart (geodesic distance
  // between their most persistent tips, the mean of both directions). Low bumps on the axis (a cow's udder,
  // its rump) lie between them. So do the tips of a limb whose twin went undetected: on a coarse remeshing of
  // the running Fox, two front paws near the symmetry plane were ends, more persistent than the nose; the two
  // most persistent ends, the rule before, were its tail and a paw, and the paw became the source
  // (docs/tuning-log.md). Its tail and nose are farther apart than either paw is from the tail.
  size_t e0 = 0, e1 = 1;
  double axis_length = -1.0;
  for (size_t i = 0; i < a.ends.size(); ++i)
    for (size_t j = i + 1; j < a.ends.size(); ++j) {
      const int p = a.ends[i].eldest, q = a.ends[j].eldest;
      const double d = 0.5 * (t.distance[p][t.vertex[q]] + t.distance[q][t.vertex[p]]);
      if (d > axis_length) axis_length = d, e0 = i, e1 = j;
    }
  // Of the two, the head is the one nearer the rest of the body: a tail reaches farther out, so the head's
  // mean geodesic distance to the surface is the lower (measured: docs/tuning-log.md). The Fox's bushy tail
  // is even bulkier than its head, so bulk cannot decide.
  const bool first = t.mean_distance[a.ends[e0].eldest] <= t.mean_distance[a.ends[e1].eldest];
  const AxisEnd &head = first ? a.ends[e0] : a.ends[e1], &tail = first ? a.ends[e1] : a.ends[e0];
  why_this << "vertex " << t.vertex[head.eldest] << " is at the end nearer the body (mean geodesic distance "
           << t.mean_distance[head.eldest] << " against " << t.mean_distance[tail.eldest]
           << " x sqrt(area)) of the two farthest apart (" << axis_length / std::sqrt(g.area)
           << " x sqrt(area)) of " << a.ends.size()
           << " ends of protrusion tips on the symmetry plane without a mirror twin: a head, not a tail";
  tips_of(head);
  return {t.vertex[head.eldest], why_this.str()};
}

}  // namespace hskel
