#include "hskel/geometry/persistent_maxima.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "hskel/core/error.h"

namespace hskel {

std::vector<PersistentMaximum> persistent_maxima(const Mesh& mesh, const Eigen::VectorXd& p, int component,
                                                 double min_persistence) {
  const int n = mesh.num_vertices();
  if (p.size() != n) throw InvalidInput("persistent_maxima: the field must have one value per vertex");
  std::vector<int> order;
  for (int i = 0; i < n; ++i) {
    const int c = mesh.vertex_component()[i];
    if (c >= 0 && (component < 0 || c == component) && std::isfinite(p[i])) order.push_back(i);
  }
  if (order.empty()) return {};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return p[a] > p[b] || (p[a] == p[b] && a < b); });
  const double range = std::max(p[order.front()] - p[order.back()], std::numeric_limits<double>::min());

  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<int> peak(n, -1);  // per root: its highest maximum
  std::vector<bool> done(n, false);
  std::vector<double> persistence(n, -1.0);
  std::vector<int> roots;
  for (int v : order) {
    int best = -1;
    roots.clear();
    for (int k = mesh.vv_offset()[v]; k < mesh.vv_offset()[v + 1]; ++k) {
      const int u = mesh.vv_index()[k];
      if (!done[u]) continue;
      const int r = find(u);
      if (std::find(roots.begin(), roots.end(), r) != roots.end()) continue;
      roots.push_back(r);
      if (best < 0 || p[peak[r]] > p[peak[best]] || (p[peak[r]] == p[peak[best]] && peak[r] < peak[best])) best = r;
    }
    done[v] = true;
    if (best < 0) {
      peak[v] = v;  // a maximum is born
      continue;
    }
    for (int r : roots)
      if (r != best) {
        persistence[peak[r]] = (p[peak[r]] - p[v]) / range;  // the lower peak dies at v
        parent[r] = best;
      }
    parent[v] = best;
  }
  persistence[order.front()] = 1.0;
  std::vector<PersistentMaximum> out;
  for (int v : order)
    if (persistence[v] >= min_persistence) out.push_back({v, persistence[v]});
  return out;
}

}  // namespace hskel
