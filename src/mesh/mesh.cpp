#include "hskel/mesh/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <Eigen/Geometry>
#include <unordered_map>

#include "hskel/core/error.h"
#include "hskel/core/union_find.h"

namespace hskel {
std::vector<std::string> MeshReport::describe() const {
  std::vector<std::string> out;
  auto add = [&](int n, const char* what) {
    if (n > 0) out.push_back(std::to_string(n) + " " + what);
  };
  add(boundary_loops, "boundary loop(s) (holes or open borders)");
  add(non_manifold_edges, "non-manifold edge(s) (more than two faces)");
  add(non_manifold_vertices, "non-manifold vertex(es) (faces around it form several fans)");
  if (components > 1) out.push_back(std::to_string(components) + " connected components");
  add(degenerate_faces, "degenerate (zero-area) face(s)");
  add(unreferenced_vertices, "unreferenced vertex(es)");
  return out;
}

Mesh::Mesh(Eigen::MatrixX3d V, Eigen::MatrixX3i F) : V_(std::move(V)), F_(std::move(F)) {
  if (V_.rows() == 0 || F_.rows() == 0) throw InvalidInput("mesh has no vertices or no faces");
  if (!V_.allFinite()) {
    for (int i = 0; i < V_.rows(); ++i)
      if (!V_.row(i).allFinite())
        throw InvalidInput("vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or Inf)");
  }
  const int n = static_cast<int>(V_.rows());
  for (int f = 0; f < F_.rows(); ++f) {
    for (int k = 0; k < 3; ++k)
      if (F_(f, k) < 0 || F_(f, k) >= n)
        throw InvalidInput("face " + std::to_string(f) + " references vertex " + std::to_string(F_(f, k)) +
                           " but the mesh has " + std::to_string(n) + " vertices");
    if (F_(f, 0) == F_(f, 1) || F_(f, 1) == F_(f, 2) || F_(f, 2) == F_(f, 0))
      throw InvalidInput("face " + std::to_string(f) + " repeats a vertex");
  }
  build_topology();
}

void Mesh::build_topology() {
  const int nv = num_vertices();
  const int nf = num_faces();

  // Edges: sort the 3F half-edges by their undirected key (a * nv + b, a < b), then by half-edge: a counting sort
  // by a, then each vertex's few half-edges by (b, half-edge), the same order as a sort of the pairs.
  std::vector<std::pair<int64_t, int>> half(3 * static_cast<size_t>(nf));
  {
    std::vector<int> start(nv + 1, 0);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) ++start[std::min(F_(f, k), F_(f, (k + 1) % 3)) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<int> pos(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        int a = F_(f, k), b = F_(f, (k + 1) % 3);
        if (a > b) std::swap(a, b);
        half[pos[a]++] = {static_cast<int64_t>(a) * nv + b, 3 * f + k};
      }
    for (int a = 0; a < nv; ++a) std::sort(half.begin() + start[a], half.begin() + start[a + 1]);
  }
  std::vector<std::array<int, 2>> edges;
  std::vector<std::vector<int>> extra;  // faces beyond the second on non-manifold edges
  FE_.resize(nf, 3);
  std::vector<std::array<int, 2>> ef;
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && half[j].first == half[i].first) ++j;
    const int e = static_cast<int>(edges.size());
    edges.push_back({static_cast<int>(half[i].first / nv), static_cast<int>(half[i].first % nv)});
    ef.push_back({-1, -1});
    for (size_t h = i; h < j; ++h) {
      const int f = half[h].second / 3, k = half[h].second % 3;
      FE_(f, k) = e;
      if (h - i < 2) ef.back()[h - i] = f;
    }
    if (j - i > 2) non_manifold_edges_.push_back(e);
    i = j;
  }
  E_.resize(static_cast<int>(edges.size()), 2);
  EF_.resize(static_cast<int>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) {
    E_(e, 0) = edges[e][0];
    E_(e, 1) = edges[e][1];
    EF_(e, 0) = ef[e][0];
    EF_(e, 1) = ef[e][1];
  }

  // Vertex-face adjacency.
  vf_offset_.assign(nv + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++vf_offset_[F_(f, k) + 1];
  std::partial_sum(vf_offset_.begin(), vf_offset_.end(), vf_offset_.begin());
  vf_index_.resize(3 * static_cast<size_t>(nf));
  {
    std::vector<int> pos(vf_offset_.begin(), vf_offset_.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) vf_index_[pos[F_(f, k)]++] = f;
  }
  // Vertex-vertex adjacency from edges.
  vv_offset_.assign(nv + 1, 0);
  for (int e = 0; e < num_edges(); ++e) {
    ++vv_offset_[E_(e, 0) + 1];
    ++vv_offset_[E_(e, 1) + 1];
  }
  std::partial_sum(vv_offset_.begin(), vv_offset_.end(), vv_offset_.begin());
  vv_index_.resize(2 * static_cast<size_t>(num_edges()));
  {
    std::vector<int> pos(vv_offset_.begin(), vv_offset_.end() - 1);
    for (int e = 0; e < num_edges(); ++e) {
      vv_index_[pos[E_(e, 0)]++] = E_(e, 1);
      vv_index_[pos[E_(e, 1)]++] = E_(e, 0);
    }
  }

  // Boundary: directed boundary half-edges a->b in face order, chained into loops.
  boundary_vertex_.assign(nv, false);
  std::unordered_multimap<int, int> next;  // start vertex -> end vertex
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int e = FE_(f, k);
      if (EF_(e, 1) < 0) {
        const int a = F_(f, k), b = F_(f, (k + 1) % 3);
        next.emplace(a, b);
        boundary_vertex_[a] = boundary_vertex_[b] = true;
      }
    }
  while (!next.empty()) {
    auto it = next.begin();
    const int start = it->first;
    std::vector<int> loop{start};
    int cur = it->second;
    next.erase(it);
    while (cur != start) {
      loop.push_back(cur);
      auto nx = next.find(cur);
      if (nx == next.end()) break;  // open chain at a non-manifold spot
      cur = nx->second;
      next.erase(nx);
    }
    boundary_loops_.push_back(std::move(loop));
  }

  // Components over faces (faces sharing a vertex are connected).
  UnionFind uf(nv);
  for (int f = 0; f < nf; ++f) {
    uf.unite(F_(f, 0), F_(f, 1));
    uf.unite(F_(f, 1), F_(f, 2));
  }
  std::vector<int> root_faces(nv, 0);
  for (int f = 0; f < nf; ++f) ++root_faces[uf.find(F_(f, 0))];
  std::vector<int> roots;
  for (int v = 0; v < nv; ++v)
    if (uf.find(v) == v && vf_offset_[v + 1] > vf_offset_[v]) roots.push_back(v);
  std::stable_sort(roots.begin(), roots.end(),
                   [&](int a, int b) { return root_faces[a] > root_faces[b]; });
  std::vector<int> root_id(nv, -1);
  for (size_t i = 0; i < roots.size(); ++i) root_id[roots[i]] = static_cast<int>(i);
  vertex_component_.assign(nv, -1);
  int unreferenced = 0;
  for (int v = 0; v < nv; ++v) {
    if (vf_offset_[v + 1] == vf_offset_[v]) {
      ++unreferenced;
      continue;
    }
    vertex_component_[v] = root_id[uf.find(v)];
  }
  face_component_.resize(nf);
  for (int f = 0; f < nf; ++f) face_component_[f] = vertex_component_[F_(f, 0)];

  // Non-manifold vertices: the faces around v must form one fan (connected through edges incident to v).
  int nm_vertices = 0;
  for (int v = 0; v < nv; ++v) {
    const int b = vf_offset_[v], c = vf_offset_[v + 1];
    if (c - b <= 1) continue;
    // The faces of v are few: their local index by a linear search.
    const auto local = [&](int g) {
      return static_cast<int>(std::find(vf_index_.begin() + b, vf_index_.begin() + c, g) - vf_index_.begin()) - b;
    };
    UnionFind fan(c - b);
    for (int i = b; i < c; ++i) {
      const int f = vf_index_[i];
      for (int k = 0; k < 3; ++k) {
        const int e = FE_(f, k);
        if (E_(e, 0) != v && E_(e, 1) != v) continue;
        for (int s = 0; s < 2; ++s) {
          const int g = EF_(e, s);
          if (g >= 0 && g != f) fan.unite(i - b, local(g));
        }
      }
    }
    int fans = 0;
    for (int i = 0; i < c - b; ++i) fans += fan.find(i) == i;
    if (fans > 1) ++nm_vertices;
  }

  int degenerate = 0;
  const double scale = bbox_diagonal();
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
    if ((b - a).cross(c - a).norm() <= 1e-14 * scale * scale) ++degenerate;
  }

  report_.boundary_loops = static_cast<int>(boundary_loops_.size());
  report_.non_manifold_edges = static_cast<int>(non_manifold_edges_.size());
  report_.non_manifold_vertices = nm_vertices;
  report_.components = static_cast<int>(roots.size());
  report_.degenerate_faces = degenerate;
  report_.unreferenced_vertices = unreferenced;
  report_.euler_characteristic = (nv - unreferenced) - num_edges() + nf;
}

int Mesh::find_edge(int a, int b) const {
  for (int i = vf_offset_[a]; i < vf_offset_[a + 1]; ++i) {
    const int f = vf_index_[i];
    for (int k = 0; k < 3; ++k) {
      const int e = FE_(f, k);
      if ((E_(e, 0) == a && E_(e, 1) == b) || (E_(e, 0) == b && E_(e, 1) == a)) return e;
    }
  }
  return -1;
}

double Mesh::bbox_diagonal() const {
  if (V_.rows() == 0) return 0.0;
  return (V_.colwise().maxCoeff() - V_.colwise().minCoeff()).norm();
}

double Mesh::mean_edge_length() const {
  if (E_.rows() == 0) return 0.0;
  double s = 0.0;
  for (int e = 0; e < E_.rows(); ++e) s += (V_.row(E_(e, 0)) - V_.row(E_(e, 1))).norm();
  return s / static_cast<double>(E_.rows());
}

double Mesh::area() const {
  double s = 0.0;
  for (int f = 0; f < F_.rows(); ++f) {
    const Eigen::Vector3d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
    s += 0.5 * (b - a).cross(c - a).norm();
  }
  return s;
}

Mesh extract_component(const Mesh& mesh, int component, std::vector<int>* vertex_map) {
  if (component < 0 || component >= mesh.num_components())
    throw InvalidInput("component " + std::to_string(component) + " does not exist (mesh has " +
                       std::to_string(mesh.num_components()) + ")");
  std::vector<int> new_index(mesh.num_vertices(), -1);
  std::vector<int> old_index;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (mesh.vertex_component()[v] == component) {
      new_index[v] = static_cast<int>(old_index.size());
      old_index.push_back(v);
    }
  int nf = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) nf += mesh.face_component()[f] == component;
  Eigen::MatrixX3d V(old_index.size(), 3);
  for (size_t i = 0; i < old_index.size(); ++i) V.row(i) = mesh.V().row(old_index[i]);
  Eigen::MatrixX3i F(nf, 3);
  int r = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (mesh.face_component()[f] == component) {
      for (int k = 0; k < 3; ++k) F(r, k) = new_index[mesh.F()(f, k)];
      ++r;
    }
  if (vertex_map) *vertex_map = old_index;
  return Mesh(std::move(V), std::move(F));
}

}  // namespace hskel
