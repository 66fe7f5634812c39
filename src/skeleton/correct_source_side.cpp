#include "correct_source_side.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hskel/core/error.h"

namespace hskel {

namespace {

// The source's vote at x (its distance field dx) over the reference's mirror pairs, each read at the pair's scale
// times the smaller of its members' distances to x, as the reference's was.
double side_vote(const ReferenceExtremities& ref, const PoseGeometry& pose, const ExtremityMatch& match,
                 const Eigen::VectorXd& dx) {
  double vote = 0.0, weight = 0.0;
  std::vector<const MirrorPair*> pairs;
  for (const MirrorPair& mp : ref.mirror_pairs) pairs.push_back(&mp);
  for (const MirrorPair& mp : ref.alike_pairs) pairs.push_back(&mp);
  for (const MirrorPair* p : pairs) {
    const MirrorPair& mp = *p;
    const Eigen::VectorXd& da = match.distance[mp.a];
    const Eigen::VectorXd& db = match.distance[mp.b];
    const double r = mp.scale * std::min(dx[match.vertices[mp.a]], dx[match.vertices[mp.b]]);
    const MirrorOrientation o = mirror_orientation(pose, dx, da, db, {r})[0];
    vote += mp.orientation.confidence * o.confidence * (mp.orientation.value * o.value < 0.0 ? -1.0 : 1.0);
    weight += mp.orientation.confidence;
  }
  return weight > 0.0 ? vote / weight : 0.0;
}

}  // namespace

SourceSide correct_source_side(const ReferenceExtremities& reference, const PoseGeometry& pose, int pose_source,
                               const ExtremityMatch& match, const std::function<int(int)>& refine,
                               double min_vote, int samples, double fit_ratio, double spacing) {
  const int ne = static_cast<int>(reference.extremities.size());
  if (static_cast<int>(match.vertices.size()) != ne || static_cast<int>(match.distance.size()) != ne)
    throw InvalidInput("correct_source_side: the match has not one vertex and distance field per reference extremity");
  SourceSide out;
  out.vertex = pose_source;
  if (reference.mirror_pairs.empty() && reference.alike_pairs.empty()) return out;
  // The matching measured the distances from the pose's source (match.from_source).
  const bool have_source_distance = match.from_source.size() == pose.mesh->num_vertices();
  out.vote = side_vote(reference, pose, match,
                       have_source_distance ? match.from_source : pose.geodesic->distance({pose_source}));
  if (!(out.vote < -min_vote)) return out;

  // Trilateration against the matched extremities, whose sides are known now.
  const PoseGeometry& rg = *reference.geometry;
  const double sr = std::sqrt(rg.area), sp = std::sqrt(pose.area);
  std::vector<double> target(ne);
  for (int e = 0; e < ne; ++e) target[e] = reference.from_source[reference.extremities[e].vertex] / sr;
  const Mesh& m = *pose.mesh;
  std::vector<double> fit(m.num_vertices(), std::numeric_limits<double>::infinity());
  double best = std::numeric_limits<double>::infinity();
  for (int x = 0; x < m.num_vertices(); ++x) {
    if (m.vertex_component()[x] != pose.component) continue;
    double f = 0.0;
    for (int e = 0; e < ne; ++e) {
      const double r = match.distance[e][x] / sp - target[e];
      f += r * r;
    }
    fit[x] = f;
    best = std::min(best, f);
  }
  std::vector<int> order;
  for (int x = 0; x < m.num_vertices(); ++x)
    if (fit[x] <= fit_ratio * best) order.push_back(x);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return fit[a] < fit[b]; });
  std::vector<Eigen::VectorXd> taken;  // distance fields of the samples tried
  for (int x : order) {
    if (static_cast<int>(taken.size()) >= samples) break;
    bool far = true;
    for (const Eigen::VectorXd& d : taken) far = far && d[x] >= spacing * sp;
    if (!far) continue;
    taken.push_back(pose.geodesic->distance({x}));
    const double v = side_vote(reference, pose, match, taken.back());
    if (v > min_vote) {
      // The best fit on this side: the sample stands for the vertices within `spacing` of it.
      const Eigen::VectorXd& dx = taken.back();
      int at = x;
      for (int y : order)
        if (dx[y] < spacing * sp && fit[y] < fit[at]) at = y;
      const double va = at == x ? v : side_vote(reference, pose, match, pose.geodesic->distance({at}));
      out.vertex = va > min_vote ? at : x;
      out.moved = true;
      out.replacement_vote = va > min_vote ? va : v;
      if (refine) {
        const int y = refine(out.vertex);
        const double vy = y == out.vertex ? out.replacement_vote
                                          : side_vote(reference, pose, match, pose.geodesic->distance({y}));
        if (vy > min_vote) out.vertex = y, out.replacement_vote = vy;
      }
      return out;
    }
  }
  return out;
}

}  // namespace hskel
