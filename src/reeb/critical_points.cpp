#include "hskel/reeb/critical_points.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "hskel/core/error.h"

namespace hskel {
namespace {

// The link of one vertex as undirected edges between its neighbours, split into fans (cycles or paths).
// Kept as reusable workspace: the vertex loop is hot (every vertex of every pose).
struct LinkWalker {
  std::vector<int> node;               // link vertices
  std::vector<std::array<int, 2>> nb;  // up to two link neighbours (local indices), -1 when absent
  std::vector<int> extra;              // link vertices with more than two link edges (non-manifold edge)

  int local(int v) {
    for (size_t i = 0; i < node.size(); ++i)
      if (node[i] == v) return static_cast<int>(i);
    node.push_back(v);
    nb.push_back({-1, -1});
    return static_cast<int>(node.size()) - 1;
  }
  void add_edge(int a, int b) {
    const int la = local(a), lb = local(b);
    for (int x : {la, lb}) {
      const int y = x == la ? lb : la;
      if (nb[x][0] < 0)
        nb[x][0] = y;
      else if (nb[x][1] < 0)
        nb[x][1] = y;
      else
        extra.push_back(x);  // only counted: makes the vertex "not a single cycle"
    }
  }
  void clear() {
    node.clear();
    nb.clear();
    extra.clear();
  }
};

}  // namespace

int CriticalVertices::index(int v) const {
  switch (type[v]) {
    case CriticalType::minimum:
    case CriticalType::maximum:
      return 1;
    case CriticalType::saddle:
      return -multiplicity[v];
    default:
      return 0;
  }
}

CriticalVertices critical_vertices(const Mesh& mesh, const Eigen::VectorXd& f) {
  const int nv = mesh.num_vertices();
  if (f.size() != nv)
    throw InvalidInput("critical_vertices: f has " + std::to_string(f.size()) + " values but the mesh has " +
                       std::to_string(nv) + " vertices");
  for (int v = 0; v < nv; ++v)
    if (std::isinf(f[v]))
      throw InvalidInput("critical_vertices: f is infinite at vertex " + std::to_string(v) +
                         " (use NaN to mark vertices outside the domain)");

  CriticalVertices out;
  out.type.assign(nv, CriticalType::absent);
  out.multiplicity.assign(nv, 0);
  out.on_boundary.assign(nv, false);

  const Eigen::MatrixX3i& F = mesh.F();
  const auto& vf_off = mesh.vf_offset();
  const auto& vf = mesh.vf_index();
  LinkWalker link;
  std::vector<char> visited;

  for (int v = 0; v < nv; ++v) {
    if (std::isnan(f[v])) continue;
    link.clear();
    for (int i = vf_off[v]; i < vf_off[v + 1]; ++i) {
      const int face = vf[i];
      int k = 0;
      while (F(face, k) != v) ++k;
      const int a = F(face, (k + 1) % 3), b = F(face, (k + 2) % 3);
      if (std::isnan(f[a]) || std::isnan(f[b])) continue;  // absent face
      link.add_edge(a, b);
    }
    const int n = static_cast<int>(link.node.size());
    if (n == 0) continue;  // no present face: absent

    // Walk the fans. Paths first (start at an end), then the remaining cycles.
    visited.assign(n, 0);
    int fans = 0, fan_multiplicity = 0, above = 0;
    bool single_cycle = false;
    bool any_path = false;
    auto sign = [&](int local_vertex) { return sos_above(f, link.node[local_vertex], v); };
    auto walk = [&](int start, bool is_cycle) {
      // Follows unvisited neighbours from `start`; returns the number of sign changes along the walk.
      int changes = 0, prev = -1, cur = start;
      const bool s0 = sign(start);
      bool s_prev = s0;
      visited[cur] = 1;
      while (true) {
        int next = -1;
        for (int j = 0; j < 2; ++j) {
          const int c = link.nb[cur][j];
          if (c >= 0 && c != prev && !visited[c]) {
            next = c;
            break;
          }
        }
        if (next < 0) break;
        const bool s = sign(next);
        changes += s != s_prev;
        s_prev = s;
        prev = cur;
        cur = next;
        visited[cur] = 1;
      }
      if (is_cycle) changes += s_prev != s0;  // close the cycle
      return changes;
    };
    for (int i = 0; i < n; ++i) above += sign(i);
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i < n; ++i) {
        if (visited[i]) continue;
        const bool is_end = link.nb[i][1] < 0;
        if (pass == 0 && !is_end) continue;
        const bool is_cycle = pass == 1;
        const int changes = walk(i, is_cycle);
        ++fans;
        if (is_cycle) {
          fan_multiplicity += changes >= 4 ? changes / 2 - 1 : 0;
          single_cycle = true;
        } else {
          any_path = true;
          fan_multiplicity += changes >= 2 ? changes - 1 : 0;
        }
      }
    }
    const bool closed_link = fans == 1 && single_cycle && !any_path && link.extra.empty();
    out.on_boundary[v] = !closed_link;

    CriticalType type = CriticalType::regular;
    int multiplicity = 0;
    if (above == n) {
      type = CriticalType::minimum;
      multiplicity = 1;
    } else if (above == 0) {
      type = CriticalType::maximum;
      multiplicity = 1;
    } else {
      multiplicity = fan_multiplicity + (fans - 1);
      if (multiplicity >= 1) type = CriticalType::saddle;
    }
    out.type[v] = type;
    out.multiplicity[v] = type == CriticalType::regular ? 0 : multiplicity;
    if (type != CriticalType::regular) {
      out.critical.push_back({v, type, out.multiplicity[v], f[v], out.on_boundary[v]});
      out.num_minima += type == CriticalType::minimum;
      out.num_maxima += type == CriticalType::maximum;
      out.num_saddles += type == CriticalType::saddle;
    }
  }
  std::sort(out.critical.begin(), out.critical.end(), [&](const CriticalVertex& a, const CriticalVertex& b) {
    return sos_above(f, b.vertex, a.vertex);
  });
  return out;
}

}  // namespace hskel
