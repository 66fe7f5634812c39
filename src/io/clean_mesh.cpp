#include "hskel/io/clean_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nanoflann.hpp>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {
namespace {

struct PointCloud {
  const Eigen::MatrixX3d& V;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(V.rows()); }
  double kdtree_get_pt(size_t i, size_t d) const {
    return V(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
                                                   PointCloud, 3, size_t>;

// representative[i] = the lowest-numbered vertex within `radius` of the representative that claimed i.
// Greedy in index order rather than transitive closure, so a chain of close vertices does not collapse.
std::vector<int> weld_by_radius(const Eigen::MatrixX3d& V, double radius) {
  const int n = static_cast<int>(V.rows());
  std::vector<int> rep(n, -1);
  PointCloud cloud{V};
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  std::vector<std::pair<size_t, double>> found;
  const nanoflann::SearchParams params(32, 0.0f, false);
  for (int i = 0; i < n; ++i) {
    if (rep[i] >= 0) continue;
    rep[i] = i;
    const double q[3] = {V(i, 0), V(i, 1), V(i, 2)};
    tree.radiusSearch(q, radius * radius, found, params);
    for (const auto& [j, d2] : found)
      if (rep[j] < 0) rep[j] = i;
  }
  return rep;
}

// Exact coincidence through the bit patterns (with -0 folded onto +0).
std::vector<int> weld_exact(const Eigen::MatrixX3d& V) {
  struct Key {
    std::array<uint64_t, 3> bits;
    bool operator==(const Key& o) const { return bits == o.bits; }
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      uint64_t h = 1469598103934665603ull;
      for (uint64_t b : k.bits) h = (h ^ b) * 1099511628211ull + (h >> 29);
      return static_cast<size_t>(h);
    }
  };
  const int n = static_cast<int>(V.rows());
  std::vector<int> rep(n);
  std::unordered_map<Key, int, Hash> first;
  first.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    Key k;
    for (int d = 0; d < 3; ++d) {
      const double x = V(i, d) == 0.0 ? 0.0 : V(i, d);
      std::memcpy(&k.bits[d], &x, sizeof x);
    }
    rep[i] = first.emplace(k, i).first->second;
  }
  return rep;
}

Mesh make_mesh(Eigen::MatrixX3d V, Eigen::MatrixX3i F, const std::string& prefix) {
  try {
    return Mesh(std::move(V), std::move(F));
  } catch (const InvalidInput& e) {
    throw InvalidInput(prefix + e.what());
  }
}

std::string fmt_tolerance(double t) {
  std::ostringstream s;
  s << t;
  return s.str();
}

}  // namespace

bool ReadMeshOptions::is_valid(std::string* why) const {
  if (std::isnan(weld_tolerance) || weld_tolerance >= 1.0) {
    if (why)
      *why =
          "weld_tolerance must be a fraction of the bounding-box diagonal below 1 (negative disables "
          "welding)";
    return false;
  }
  return true;
}

Mesh clean_mesh(Eigen::MatrixX3d V, Eigen::MatrixX3i F, const ReadMeshOptions& options,
                const Reporter& reporter, const std::string& what) {
  const std::string prefix = what + ": ";
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput(prefix + "invalid ReadMeshOptions: " + why);
  const int nv = static_cast<int>(V.rows());
  for (int i = 0; i < nv; ++i)
    if (!V.row(i).allFinite())
      throw InvalidInput(prefix + "vertex " + std::to_string(i) +
                         " has a non-finite coordinate (NaN or Inf)");
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= nv)
        throw InvalidInput(prefix + "face " + std::to_string(f) + " references vertex " +
                           std::to_string(F(f, k)) + " but there are " + std::to_string(nv) + " vertices");
  if (F.rows() == 0) throw InvalidInput(prefix + "no triangles");

  const double diagonal = nv > 0 ? (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm() : 0.0;

  // 1. Weld.
  std::vector<int> rep(nv);
  std::iota(rep.begin(), rep.end(), 0);
  if (options.weld_tolerance >= 0) {
    const double radius = options.weld_tolerance * diagonal;
    // A squared radius that overflows (coordinates beyond ~1e150) would weld everything: weld exactly.
    rep = radius > 0 && std::isfinite(radius * radius) ? weld_by_radius(V, radius) : weld_exact(V);
    int welded = 0;
    for (int i = 0; i < nv; ++i) welded += rep[i] != i;
    if (welded > 0)
      reporter.warn(prefix + "welded " + std::to_string(welded) + " vertex(es) onto coincident ones (" +
                    std::to_string(nv) + " -> " + std::to_string(nv - welded) + " vertices, tolerance " +
                    fmt_tolerance(options.weld_tolerance) + " x bbox diagonal)");
    for (int f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) F(f, k) = rep[F(f, k)];
  }

  // 2. Degenerate and duplicate faces. Zero area uses the same threshold as MeshReport::degenerate_faces.
  const int nf = static_cast<int>(F.rows());
  std::vector<char> keep(nf, 1);
  int repeated = 0, zero_area = 0, duplicates = 0;
  for (int f = 0; f < nf; ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    if (a == b || b == c || c == a) {
      keep[f] = 0;
      ++repeated;
    } else if (options.remove_degenerate_faces) {
      const Eigen::Vector3d pa = V.row(a), pb = V.row(b), pc = V.row(c);
      if ((pb - pa).cross(pc - pa).norm() <= 1e-14 * diagonal * diagonal) {
        keep[f] = 0;
        ++zero_area;
      }
    }
  }
  {
    std::vector<std::array<int, 3>> key(nf);
    for (int f = 0; f < nf; ++f) {
      key[f] = {F(f, 0), F(f, 1), F(f, 2)};
      std::sort(key[f].begin(), key[f].end());
    }
    std::vector<int> order;
    order.reserve(nf);
    for (int f = 0; f < nf; ++f)
      if (keep[f]) order.push_back(f);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return key[x] < key[y]; });
    for (size_t i = 1; i < order.size(); ++i)
      if (key[order[i]] == key[order[i - 1]]) {
        keep[order[i]] = 0;  // stable sort: the earlier face of equal keys comes first and is kept
        ++duplicates;
      }
  }
  if (repeated > 0)
    reporter.warn(prefix + "dropped " + std::to_string(repeated) + " face(s) with a repeated vertex" +
                  (options.weld_tolerance >= 0 ? " (after welding)" : ""));
  if (zero_area > 0) reporter.warn(prefix + "dropped " + std::to_string(zero_area) + " zero-area face(s)");
  if (duplicates > 0) reporter.warn(prefix + "dropped " + std::to_string(duplicates) + " duplicate face(s)");
  const int kept_faces = static_cast<int>(std::count(keep.begin(), keep.end(), 1));
  if (kept_faces == 0)
    throw InvalidInput(prefix + "no face left after clean-up (all " + std::to_string(nf) +
                       " are degenerate or duplicates)");

  // 3. Compact the vertices: welded-away ones always go, unreferenced ones on request.
  std::vector<char> used(nv, 0);
  for (int f = 0; f < nf; ++f)
    if (keep[f])
      for (int k = 0; k < 3; ++k) used[F(f, k)] = 1;
  std::vector<int> new_index(nv, -1);
  int count = 0, unreferenced = 0;
  for (int i = 0; i < nv; ++i) {
    if (rep[i] != i) continue;
    if (!used[i]) {
      ++unreferenced;
      if (options.remove_unreferenced_vertices) continue;
    }
    new_index[i] = count++;
  }
  if (unreferenced > 0 && options.remove_unreferenced_vertices)
    reporter.warn(prefix + "dropped " + std::to_string(unreferenced) + " unreferenced vertex(es)");

  if (count == nv && kept_faces == nf) return make_mesh(std::move(V), std::move(F), prefix);
  Eigen::MatrixX3d V2(count, 3);
  for (int i = 0; i < nv; ++i)
    if (new_index[i] >= 0) V2.row(new_index[i]) = V.row(i);
  Eigen::MatrixX3i F2(kept_faces, 3);
  int r = 0;
  for (int f = 0; f < nf; ++f)
    if (keep[f]) {
      for (int k = 0; k < 3; ++k) F2(r, k) = new_index[F(f, k)];
      ++r;
    }
  return make_mesh(std::move(V2), std::move(F2), prefix);
}

}  // namespace hskel
