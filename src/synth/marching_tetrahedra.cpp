#include "hskel/synth/marching_tetrahedra.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {
namespace {

// Corner c of a cube is at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1). The six tetrahedra of the Kuhn split
// are the monotone paths 0 -> a -> a|b -> 7 over the permutations (a, b, c) of the axis bits {1, 2, 4}.
constexpr std::array<std::array<int, 4>, 6> kKuhnTets = {{
    {{0, 1, 3, 7}},
    {{0, 1, 5, 7}},
    {{0, 2, 3, 7}},
    {{0, 2, 6, 7}},
    {{0, 4, 5, 7}},
    {{0, 4, 6, 7}},
}};

// Central-difference gradient; the step is small relative to the grid cell (phi is smooth at that scale).
Eigen::Vector3d numerical_gradient(const ImplicitFunction& phi, const Eigen::Vector3d& x, double step) {
  Eigen::Vector3d g;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d p = x, m = x;
    p[a] += step;
    m[a] -= step;
    g[a] = (phi(p) - phi(m)) / (2.0 * step);
  }
  return g;
}

void project_onto_surface(const ImplicitFunction& phi, Eigen::Vector3d& x, int steps, double grad_step) {
  for (int s = 0; s < steps; ++s) {
    const double f = phi(x);
    if (std::abs(f) < 1e-15) return;
    const Eigen::Vector3d g = numerical_gradient(phi, x, grad_step);
    const double g2 = g.squaredNorm();
    if (!(g2 > 1e-20)) return;  // at a critical point of phi: no direction to project along
    x -= (f / g2) * g;
  }
}

// Tangential Laplacian relaxation (see the header). Jacobi updates: every vertex moves from the previous
// positions, so the result does not depend on the vertex order. No fold-over guard: early rounds may fold
// a sliver over transiently and later rounds untangle it, and freezing vertices there (tried) leaves worse
// triangles. Folds that survive happen only when the cell is close to the local radius of curvature;
// callers that need it check the orientation of the result (synthetic_figure does, and refines the grid).
void relax(const ImplicitFunction& phi, std::vector<Eigen::Vector3d>& X,
           const std::vector<Eigen::Vector3i>& T, const MarchingTetrahedraOptions& options, double cell) {
  const int n = static_cast<int>(X.size());
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(T.size() * 6);
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k) {
      pairs.emplace_back(t[k], t[(k + 1) % 3]);
      pairs.emplace_back(t[(k + 1) % 3], t[k]);
    }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<int> offset(n + 1, 0);
  for (const auto& p : pairs) ++offset[p.first + 1];
  for (int v = 0; v < n; ++v) offset[v + 1] += offset[v];

  const double grad_step = 1e-4 * cell;
  std::vector<Eigen::Vector3d> next(n);
  for (int it = 0; it < options.relax_iterations; ++it) {
    for (int v = 0; v < n; ++v) {
      const int begin = offset[v], end = offset[v + 1];
      Eigen::Vector3d x = X[v];
      if (end > begin) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int i = begin; i < end; ++i) c += X[pairs[i].second];
        c /= static_cast<double>(end - begin);
        Eigen::Vector3d d = c - x;
        const Eigen::Vector3d g = numerical_gradient(phi, x, grad_step);
        if (g.squaredNorm() > 1e-20) {
          const Eigen::Vector3d normal = g.normalized();
          d -= d.dot(normal) * normal;
        }
        x += d;
      }
      project_onto_surface(phi, x, options.projection_steps, grad_step);
      next[v] = x;
    }
    X.swap(next);
  }
}

}  // namespace

bool MarchingTetrahedraOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (relax_iterations < 0) return fail("relax_iterations must be >= 0");
  if (projection_steps < 0) return fail("projection_steps must be >= 0");
  if (!(zero_nudge > 0.0) || !std::isfinite(zero_nudge))
    return fail("zero_nudge must be positive and finite");
  if (!(max_nodes >= 8.0)) return fail("max_nodes must be >= 8");
  return true;
}

IsoGrid iso_grid_around(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell, int padding_cells,
                        const Eigen::Vector3d& shift) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw InvalidInput("iso_grid_around: cell must be positive and finite");
  if (!lo.allFinite() || !hi.allFinite() || (hi.array() < lo.array()).any())
    throw InvalidInput("iso_grid_around: the box [lo, hi] is empty or not finite");
  if ((shift.array() < 0.0).any() || (shift.array() > 1.0).any())
    throw InvalidInput("iso_grid_around: shift components must be in [0, 1]");
  if (padding_cells < 0) throw InvalidInput("iso_grid_around: padding_cells must be >= 0");
  IsoGrid grid;
  grid.cell = cell;
  grid.origin = lo - (padding_cells + shift.array()).matrix() * cell;
  for (int a = 0; a < 3; ++a) {
    const double cells = std::ceil((hi[a] - grid.origin[a]) / cell) + padding_cells;
    if (cells > 1e6) throw InvalidInput("iso_grid_around: the box is too large for the cell size");
    grid.nodes[a] = static_cast<int>(cells) + 1;
  }
  return grid;
}

IsoSurface marching_tetrahedra(const ImplicitFunction& phi, const IsoGrid& grid,
                               const MarchingTetrahedraOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("marching_tetrahedra: " + why);
  if (!phi) throw InvalidInput("marching_tetrahedra: the implicit function is empty");
  if (!(grid.cell > 0.0) || !std::isfinite(grid.cell) || !grid.origin.allFinite())
    throw InvalidInput("marching_tetrahedra: the grid cell must be positive and the origin finite");
  if ((grid.nodes.array() < 2).any())
    throw InvalidInput("marching_tetrahedra: the grid needs at least 2 nodes along each axis");
  const std::int64_t nx = grid.nodes.x(), ny = grid.nodes.y(), nz = grid.nodes.z();
  if (static_cast<double>(nx) * ny * nz > options.max_nodes)
    throw InvalidInput("marching_tetrahedra: the grid has " + std::to_string(nx * ny * nz) +
                       " nodes, more than max_nodes; use a larger cell");

  auto node_id = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + nx * (j + ny * k); };
  auto node_position = [&](std::int64_t id) {
    const std::int64_t i = id % nx, j = (id / nx) % ny, k = id / (nx * ny);
    return Eigen::Vector3d(grid.origin + grid.cell * Eigen::Vector3d(double(i), double(j), double(k)));
  };

  std::vector<double> value(static_cast<std::size_t>(nx * ny * nz));
  for (std::int64_t id = 0; id < nx * ny * nz; ++id) {
    double f = phi(node_position(id));
    if (!std::isfinite(f))
      throw InvalidInput("marching_tetrahedra: phi is not finite at grid node " + std::to_string(id));
    // A sample exactly on the surface would put a vertex on a node, shared by many tetrahedra with zero-area
    // triangles between them; pushing it to the outside keeps every crossing strictly inside its edge.
    if (std::abs(f) < options.zero_nudge) f = options.zero_nudge;
    value[static_cast<std::size_t>(id)] = f;
  }

  std::vector<Eigen::Vector3d> X;
  std::vector<Eigen::Vector3i> T;
  std::unordered_map<std::uint64_t, int> edge_vertex;
  const std::uint64_t key_base = static_cast<std::uint64_t>(nx * ny * nz);
  auto crossing = [&](std::int64_t a, std::int64_t b) {
    if (a > b) std::swap(a, b);  // one canonical order, so the position does not depend on the caller
    const std::uint64_t key = static_cast<std::uint64_t>(a) * key_base + static_cast<std::uint64_t>(b);
    const auto found = edge_vertex.find(key);
    if (found != edge_vertex.end()) return found->second;
    const double fa = value[static_cast<std::size_t>(a)], fb = value[static_cast<std::size_t>(b)];
    const double t = fa / (fa - fb);
    const Eigen::Vector3d pa = node_position(a), pb = node_position(b);
    X.push_back(pa + t * (pb - pa));
    const int v = static_cast<int>(X.size()) - 1;
    edge_vertex.emplace(key, v);
    return v;
  };

  for (std::int64_t k = 0; k + 1 < nz; ++k)
    for (std::int64_t j = 0; j + 1 < ny; ++j)
      for (std::int64_t i = 0; i + 1 < nx; ++i) {
        std::array<std::int64_t, 8> id;
        std::array<double, 8> f;
        int negative = 0;
        for (int c = 0; c < 8; ++c) {
          id[c] = node_id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          f[c] = value[static_cast<std::size_t>(id[c])];
          negative += f[c] < 0.0;
        }
        if (negative == 0 || negative == 8) continue;
        for (const auto& tet : kKuhnTets) {
          int inside[4], outside[4], ni = 0, no = 0;
          for (int c : tet) (f[c] < 0.0 ? inside[ni++] : outside[no++]) = c;
          if (ni == 0 || no == 0) continue;
          // Orientation is decided on the triangle through the edge midpoints: it has the same orientation
          // as the true crossing triangle for every crossing in (0, 1) but never degenerates, so the test is
          // reliable even when the crossings sit next to a node.
          auto corner = [&](int c) {
            return Eigen::Vector3d(double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1));
          };
          Eigen::Vector3d to_outside = Eigen::Vector3d::Zero();
          for (int q = 0; q < no; ++q) to_outside += corner(outside[q]) / no;
          for (int q = 0; q < ni; ++q) to_outside -= corner(inside[q]) / ni;
          if (ni == 1 || no == 1) {
            const int lone = ni == 1 ? inside[0] : outside[0];
            const int* rest = ni == 1 ? outside : inside;
            std::array<int, 3> e = {rest[0], rest[1], rest[2]};
            const Eigen::Vector3d m0 = corner(lone) + corner(e[0]), m1 = corner(lone) + corner(e[1]),
                                  m2 = corner(lone) + corner(e[2]);
            if ((m1 - m0).cross(m2 - m0).dot(to_outside) < 0.0) std::swap(e[1], e[2]);
            T.emplace_back(crossing(id[lone], id[e[0]]), crossing(id[lone], id[e[1]]),
                           crossing(id[lone], id[e[2]]));
          } else {
            // Two inside (a, b), two outside (c, d): the crossing is the quad ac, ad, bd, bc.
            const int a = inside[0], b = inside[1], c = outside[0], d = outside[1];
            std::array<std::pair<int, int>, 4> quad = {{{a, c}, {a, d}, {b, d}, {b, c}}};
            auto mid = [&](const std::pair<int, int>& e) {
              return Eigen::Vector3d(corner(e.first) + corner(e.second));
            };
            if ((mid(quad[2]) - mid(quad[0])).cross(mid(quad[3]) - mid(quad[1])).dot(to_outside) < 0.0)
              std::swap(quad[1], quad[3]);
            std::array<int, 4> q;
            for (int s = 0; s < 4; ++s) q[s] = crossing(id[quad[s].first], id[quad[s].second]);
            // The diagonal is inside the tetrahedron and shared with nobody: take the shorter one.
            if ((X[q[0]] - X[q[2]]).squaredNorm() <= (X[q[1]] - X[q[3]]).squaredNorm()) {
              T.emplace_back(q[0], q[1], q[2]);
              T.emplace_back(q[0], q[2], q[3]);
            } else {
              T.emplace_back(q[1], q[2], q[3]);
              T.emplace_back(q[1], q[3], q[0]);
            }
          }
        }
      }

  if (options.relax_iterations > 0 && !T.empty()) relax(phi, X, T, options, grid.cell);

  IsoSurface out;
  out.V.resize(static_cast<Eigen::Index>(X.size()), 3);
  for (std::size_t v = 0; v < X.size(); ++v) out.V.row(static_cast<Eigen::Index>(v)) = X[v].transpose();
  out.F.resize(static_cast<Eigen::Index>(T.size()), 3);
  for (std::size_t t = 0; t < T.size(); ++t) out.F.row(static_cast<Eigen::Index>(t)) = T[t].transpose();
  return out;
}

}  // namespace hskel
