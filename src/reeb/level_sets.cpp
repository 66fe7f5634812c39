#include "hskel/reeb/level_sets.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "hskel/core/error.h"

namespace hskel {
namespace {

// One segment of a level inside one face: it enters the face through `from` (the edge crossed from above to
// below in the face's counter-clockwise order) and leaves through `to`, so the region above is on its left.
struct Segment {
  int face;
  int from;
  int to;
};

void check_field(const Mesh& mesh, const Eigen::VectorXd& x, const char* name, bool optional) {
  const int nv = mesh.num_vertices();
  if (optional && x.size() == 0) return;
  if (x.size() != nv)
    throw InvalidInput(std::string("level sets: ") + name + " has " + std::to_string(x.size()) +
                       " values but the mesh has " + std::to_string(nv) + " vertices" +
                       (optional ? " (pass an empty vector to skip it)" : ""));
}

// Reverses the order of a chain in place, keeping "segment k joins points k and k+1".
void reverse_chain(std::vector<int>& edges, std::vector<int>& faces, bool closed) {
  std::reverse(edges.begin(), edges.end());
  std::reverse(faces.begin(), faces.end());
  // Closed: after reversal face k lies between points k-1 and k; rotate to restore the convention.
  if (closed && faces.size() > 1) std::rotate(faces.begin(), faces.begin() + 1, faces.end());
}

Isocurve make_isocurve(const Mesh& mesh, const Eigen::VectorXd& f, double c, const Eigen::VectorXd& H,
                       const Eigen::VectorXd& K, std::vector<int>&& edges, std::vector<int>&& faces,
                       bool closed) {
  Isocurve curve;
  curve.value = c;
  curve.closed = closed;
  const int np = static_cast<int>(edges.size());
  curve.points.resize(np, 3);
  curve.t.resize(np);
  std::vector<double> h(np, 0.0), k(np, 0.0);
  const bool has_h = H.size() > 0, has_k = K.size() > 0;
  const Eigen::MatrixX3d& V = mesh.V();
  const Eigen::MatrixX2i& E = mesh.E();
  for (int i = 0; i < np; ++i) {
    const int a = E(edges[i], 0), b = E(edges[i], 1);
    // One end is below c and the other at or above it, so f[a] != f[b].
    const double t = (c - f[a]) / (f[b] - f[a]);
    curve.t[i] = t;
    curve.points.row(i) = (1.0 - t) * V.row(a) + t * V.row(b);
    if (has_h) h[i] = (1.0 - t) * H[a] + t * H[b];
    if (has_k) k[i] = (1.0 - t) * K[a] + t * K[b];
  }
  const int ns = closed ? np : np - 1;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (int s = 0; s < ns; ++s) {
    const int i = s, j = (s + 1) % np;
    const double l = (curve.points.row(j) - curve.points.row(i)).norm();
    curve.length += l;
    weighted += 0.5 * l * (curve.points.row(i) + curve.points.row(j)).transpose();
    curve.integral_H += 0.5 * l * (h[i] + h[j]);
    curve.integral_K += 0.5 * l * (k[i] + k[j]);
  }
  if (curve.length > 0.0)
    curve.center = weighted / curve.length;
  else if (np > 0)
    curve.center = curve.points.colwise().mean().transpose();
  curve.edges = std::move(edges);
  curve.faces = std::move(faces);
  return curve;
}

}  // namespace

std::vector<std::vector<Isocurve>> level_sets(const Mesh& mesh, const Eigen::VectorXd& f,
                                              const std::vector<double>& values, const Eigen::VectorXd& H,
                                              const Eigen::VectorXd& K) {
  check_field(mesh, f, "f", false);
  check_field(mesh, H, "H", true);
  check_field(mesh, K, "K", true);
  for (int v = 0; v < f.size(); ++v)
    if (std::isinf(f[v]))
      throw InvalidInput("level sets: f is infinite at vertex " + std::to_string(v) +
                         " (use NaN to mark vertices outside the domain)");
  for (double c : values)
    if (!std::isfinite(c)) throw InvalidInput("level sets: an isovalue is not finite");

  const int nl = static_cast<int>(values.size());
  std::vector<std::vector<Isocurve>> result(nl);
  if (nl == 0) return result;

  // Sorted levels; order[j] is the caller's index of the j-th smallest value.
  std::vector<int> order(nl);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  std::vector<double> sorted(nl);
  for (int j = 0; j < nl; ++j) sorted[j] = values[order[j]];

  const Eigen::MatrixX3i& F = mesh.F();
  const Eigen::MatrixX3i& FE = mesh.FE();
  const int nf = mesh.num_faces();

  // Pass 1: for each face the sorted levels it spans, c in (min f, max f]: those put at least one corner
  // below (f < c) and one at or above. Counting first lets the segments of all levels share one array.
  std::vector<int> first(nf, 0), last(nf, 0);
  std::vector<int> count(nl + 1, 0);
  for (int t = 0; t < nf; ++t) {
    const double a = f[F(t, 0)], b = f[F(t, 1)], c = f[F(t, 2)];
    if (std::isnan(a) || std::isnan(b) || std::isnan(c)) continue;
    const double lo = std::min({a, b, c}), hi = std::max({a, b, c});
    first[t] = static_cast<int>(std::upper_bound(sorted.begin(), sorted.end(), lo) - sorted.begin());
    last[t] =
        static_cast<int>(std::upper_bound(sorted.begin() + first[t], sorted.end(), hi) - sorted.begin());
    for (int j = first[t]; j < last[t]; ++j) ++count[j + 1];
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  std::vector<Segment> segments(count[nl]);
  {
    std::vector<int> pos(count.begin(), count.end() - 1);
    for (int t = 0; t < nf; ++t) {
      if (first[t] >= last[t]) continue;
      const double fv[3] = {f[F(t, 0)], f[F(t, 1)], f[F(t, 2)]};
      for (int j = first[t]; j < last[t]; ++j) {
        const double c = sorted[j];
        Segment s{t, -1, -1};
        for (int k = 0; k < 3; ++k) {
          const bool below_k = fv[k] < c, below_next = fv[(k + 1) % 3] < c;
          if (!below_k && below_next) s.from = FE(t, k);
          if (below_k && !below_next) s.to = FE(t, k);
        }
        segments[pos[j]++] = s;
      }
    }
  }

  // Pass 2: chain each level. slot[e] holds the (at most two) segments of the current level on edge e; the
  // arrays are shared by all levels and reset after each one, so a level costs its own segment count.
  const int ne = mesh.num_edges();
  std::vector<std::array<int, 2>> slot(ne, {-1, -1});
  std::vector<char> visited;
  for (int j = 0; j < nl; ++j) {
    const int s0 = count[j], s1 = count[j + 1];
    if (s0 == s1) continue;
    const double c = sorted[j];
    for (int s = s0; s < s1; ++s)
      for (int e : {segments[s].from, segments[s].to}) {
        if (slot[e][0] < 0)
          slot[e][0] = s;
        else if (slot[e][1] < 0)
          slot[e][1] = s;
        // A third segment on a non-manifold edge stays unlinked there: its chain ends on that edge.
      }
    visited.assign(s1 - s0, 0);
    // The other segment on e, or -1 (also for a segment left out of e's slots on a non-manifold edge).
    auto other_on = [&](int e, int s) {
      if (slot[e][0] == s) return slot[e][1];
      if (slot[e][1] == s) return slot[e][0];
      return -1;
    };
    auto single_on = [&](int e, int s) { return other_on(e, s) < 0; };
    std::vector<Isocurve>& out = result[order[j]];

    // Walks from segment `start`, entering it through edge `entry`.
    auto walk = [&](int start, int entry, bool expect_closed) {
      std::vector<int> edges{entry}, faces;
      int forward = 0, backward = 0;
      int s = start, e_in = entry;
      bool closed = false;
      while (true) {
        visited[s - s0] = 1;
        const Segment& seg = segments[s];
        const bool fwd = e_in == seg.from;
        const int e_out = fwd ? seg.to : seg.from;
        (fwd ? forward : backward) += 1;
        faces.push_back(seg.face);
        const int next = other_on(e_out, s);
        if (expect_closed && next == start) {
          closed = true;
          break;
        }
        edges.push_back(e_out);
        if (next < 0 || visited[next - s0]) break;
        s = next;
        e_in = e_out;
      }
      if (backward > forward) reverse_chain(edges, faces, closed);
      out.push_back(make_isocurve(mesh, f, c, H, K, std::move(edges), std::move(faces), closed));
    };
    // Open chains first, from their ends (edges holding a single segment: boundary or absent neighbour).
    for (int s = s0; s < s1; ++s) {
      if (visited[s - s0]) continue;
      if (single_on(segments[s].from, s))
        walk(s, segments[s].from, false);
      else if (single_on(segments[s].to, s))
        walk(s, segments[s].to, false);
    }
    // What remains are loops.
    for (int s = s0; s < s1; ++s)
      if (!visited[s - s0]) walk(s, segments[s].from, true);

    for (int s = s0; s < s1; ++s)
      for (int e : {segments[s].from, segments[s].to}) slot[e] = {-1, -1};
  }
  return result;
}

std::vector<Isocurve> level_set(const Mesh& mesh, const Eigen::VectorXd& f, double value,
                                const Eigen::VectorXd& H, const Eigen::VectorXd& K) {
  return std::move(level_sets(mesh, f, {value}, H, K).front());
}

}  // namespace hskel
