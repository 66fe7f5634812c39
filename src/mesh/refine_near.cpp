#include "hskel/mesh/refine_near.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <unordered_map>

#include "hskel/core/error.h"
#include "hskel/mesh/closest_point.h"

namespace hskel {
namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

RefinedMesh refine_near(const Mesh& mesh, const std::vector<int>& centres, double reach, double max_edge) {
  if (!(max_edge > 0.0)) throw InvalidInput("refine_near: max_edge must be > 0");
  for (int c : centres)
    if (c < 0 || c >= mesh.num_vertices())
      throw InvalidInput("refine_near: centre " + std::to_string(c) + " is out of range");
  std::vector<Eigen::Vector3d> V(mesh.num_vertices());
  for (int i = 0; i < mesh.num_vertices(); ++i) V[i] = mesh.V().row(i).transpose();
  std::vector<Eigen::Vector3d> C;
  for (int c : centres) C.push_back(V[c]);
  std::vector<Eigen::Vector3i> F(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) F[f] = mesh.F().row(f).transpose();

  // An edge is near when it passes within reach of a centre: the centre's own edges always are, however long.
  auto near = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    for (const auto& c : C)
      if (point_segment_distance(c, p, q) <= reach) return true;
    return false;
  };
  auto wants_split = [&](int a, int b) {
    return (V[a] - V[b]).squaredNorm() > max_edge * max_edge && near(V[a], V[b]);
  };

  // Faces per edge, filled lazily: an edge no split has touched still has the input's faces. An empty list marks
  // an edge that was split.
  std::unordered_map<std::uint64_t, std::vector<int>> faces_of;
  auto faces_of_edge = [&](int a, int b) -> std::vector<int>& {
    auto [it, inserted] = faces_of.try_emplace(edge_key(a, b));
    // Only an input edge can be missing (every edge at a new vertex is registered when it is made).
    if (inserted && a < mesh.num_vertices() && b < mesh.num_vertices())
      for (int k = mesh.vf_offset()[a]; k < mesh.vf_offset()[a + 1]; ++k) {
        const int f = mesh.vf_index()[k];
        const auto has = [&](int x) { return F[f][0] == x || F[f][1] == x || F[f][2] == x; };
        if (has(a) && has(b)) it->second.push_back(f);
      }
    return it->second;
  };
  // A strict order on edges, by length and then by key, so that every face has one longest edge.
  auto longer = [&](int a, int b, int c, int d) {
    const double l1 = (V[a] - V[b]).squaredNorm(), l2 = (V[c] - V[d]).squaredNorm();
    return l1 != l2 ? l1 > l2 : edge_key(a, b) > edge_key(c, d);
  };

  int added = 0;
  std::vector<std::pair<int, int>> made;  // edges made by the last splits
  // Rivara's longest-edge bisection: an edge is split once it is the longest edge of each of its faces; a face
  // whose longest edge is another has that edge split first (which may reach beyond `reach`).
  std::function<void(int, int)> split = [&](int a, int b) {
    for (bool again = true; again;) {
      again = false;
      for (int f : std::vector<int>(faces_of_edge(a, b))) {
        int la = a, lb = b;
        for (int k = 0; k < 3; ++k) {
          const int u = F[f][k], w = F[f][(k + 1) % 3];
          if (longer(u, w, la, lb)) la = u, lb = w;
        }
        if (edge_key(la, lb) != edge_key(a, b)) {
          split(la, lb);
          again = true;
          break;
        }
      }
    }
    std::vector<int>& list = faces_of_edge(a, b);
    if (list.empty()) return;  // split already (by the recursion)
    const std::vector<int> faces = list;
    list.clear();
    const int m = static_cast<int>(V.size());
    V.push_back(0.5 * (V[a] + V[b]));
    ++added;
    for (int f : faces) {
      // Rotate so that the face reads (u, w, c) with {u, w} = {a, b}, in the face's own orientation.
      int k = 0;
      while (!((F[f][k] == a && F[f][(k + 1) % 3] == b) || (F[f][k] == b && F[f][(k + 1) % 3] == a))) ++k;
      const int u = F[f][k], w = F[f][(k + 1) % 3], c = F[f][(k + 2) % 3];
      faces_of_edge(c, u);  // registered before the face changes
      std::vector<int>& wc = faces_of_edge(w, c);
      const int g = static_cast<int>(F.size());
      std::replace(wc.begin(), wc.end(), f, g);
      F[f] = Eigen::Vector3i(u, m, c);
      F.push_back(Eigen::Vector3i(m, w, c));
      faces_of[edge_key(u, m)].push_back(f);
      faces_of[edge_key(m, w)].push_back(g);
      auto& mc = faces_of[edge_key(m, c)];
      mc.push_back(f);
      mc.push_back(g);
      made.emplace_back(m, c);
    }
    made.emplace_back(a, m);
    made.emplace_back(m, b);
  };

  // Longest first: the queue holds every edge that wants a split, the input's and then the new ones near the
  // centres (lengths only shrink, so an edge popped after its split is skipped).
  std::priority_queue<std::pair<double, std::uint64_t>> queue;
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int a = mesh.E()(e, 0), b = mesh.E()(e, 1);
    if (wants_split(a, b)) queue.push({(V[a] - V[b]).squaredNorm(), edge_key(a, b)});
  }
  while (!queue.empty()) {
    const std::uint64_t key = queue.top().second;
    queue.pop();
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    if (faces_of_edge(a, b).empty()) continue;
    made.clear();
    split(a, b);
    for (const auto& [u, w] : made)
      if (wants_split(u, w)) queue.push({(V[u] - V[w]).squaredNorm(), edge_key(u, w)});
  }

  RefinedMesh r;
  r.added = added;
  if (added == 0) {
    r.mesh = mesh;
    return r;
  }
  Eigen::MatrixX3d Vm(static_cast<int>(V.size()), 3);
  for (int i = 0; i < Vm.rows(); ++i) Vm.row(i) = V[i].transpose();
  Eigen::MatrixX3i Fm(static_cast<int>(F.size()), 3);
  for (int f = 0; f < Fm.rows(); ++f) Fm.row(f) = F[f].transpose();
  r.mesh = Mesh(std::move(Vm), std::move(Fm));
  return r;
}

}  // namespace hskel
