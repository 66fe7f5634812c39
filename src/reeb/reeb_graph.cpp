#include "hskel/reeb/reeb_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "hskel/core/error.h"
#include "hskel/core/union_find.h"

namespace hskel {
namespace {


struct LevelSpec {
  double value;
  int uniform_index;
  int saddle_vertex;
};

// What one band component holds.
struct BandComponent {
  int band = -1;
  std::vector<int> floor_nodes, ceiling_nodes;  // isocurve nodes at the levels below / above
  std::vector<int> extrema;                     // extreme vertices inside
  std::vector<int> saddles;                     // saddle vertices inside
  int euler = 0;                                // sum of PL indices of the critical vertices inside
  bool touches_boundary = false;                // chi of the vertices says nothing about its topology
};

}  // namespace

bool ReebGraphOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (num_levels < 2)
    return fail("num_levels must be at least 2 (got " + std::to_string(num_levels) +
                "); the paper uses 200 uniform levels");
  if (!(critical_level_offset > 0.0 && critical_level_offset <= 0.5))
    return fail("critical_level_offset must be in (0, 0.5] (got " + std::to_string(critical_level_offset) +
                ")");
  return true;
}

ReebGraph reeb_graph(const Mesh& mesh, const Eigen::VectorXd& f, const Eigen::VectorXd& H,
                     const Eigen::VectorXd& K, const ReebGraphOptions& options, const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("reeb_graph: " + why);
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  if (f.size() != nv)
    throw InvalidInput("reeb_graph: f has " + std::to_string(f.size()) + " values but the mesh has " +
                       std::to_string(nv) + " vertices");
  if (H.size() != 0 && H.size() != nv)
    throw InvalidInput("reeb_graph: H has " + std::to_string(H.size()) + " values but the mesh has " +
                       std::to_string(nv) + " vertices (pass an empty vector to skip ∫H dl)");
  if (K.size() != 0 && K.size() != nv)
    throw InvalidInput("reeb_graph: K has " + std::to_string(K.size()) + " values but the mesh has " +
                       std::to_string(nv) + " vertices (pass an empty vector to skip ∫K dl)");

  reporter.progress("reeb graph", 0.0);
  ReebGraph g;
  g.critical = critical_vertices(mesh, f);  // also rejects infinite values

  const Eigen::MatrixX3i& F = mesh.F();
  const Eigen::MatrixX3d& V = mesh.V();
  std::vector<char> present(nf, 0);
  double fmin = std::numeric_limits<double>::infinity(), fmax = -fmin;
  int num_present = 0;
  for (int t = 0; t < nf; ++t) {
    const double a = f[F(t, 0)], b = f[F(t, 1)], c = f[F(t, 2)];
    if (std::isnan(a) || std::isnan(b) || std::isnan(c)) continue;
    present[t] = 1;
    ++num_present;
    fmin = std::min({fmin, a, b, c});
    fmax = std::max({fmax, a, b, c});
  }
  if (num_present == 0)
    throw InvalidInput(
        "reeb_graph: f is NaN on a corner of every face; give finite values on at least one "
        "component");
  if (!(fmax > fmin))
    throw InvalidInput("reeb_graph: f is constant (" + std::to_string(fmin) +
                       ") on its finite faces; the Reeb graph needs a non-constant function");
  g.min_value = fmin;
  g.max_value = fmax;
  const double range = fmax - fmin;

  // ---- Levels --------------------------------------------------------------------------------------------
  std::vector<double> vertex_values;
  vertex_values.reserve(nv);
  for (int v = 0; v < nv; ++v)
    if (!std::isnan(f[v])) vertex_values.push_back(f[v]);
  std::sort(vertex_values.begin(), vertex_values.end());
  vertex_values.erase(std::unique(vertex_values.begin(), vertex_values.end()), vertex_values.end());
  // Neighbouring distinct vertex values of x (NaN when there is none).
  const double none = std::numeric_limits<double>::quiet_NaN();
  auto prev_value = [&](double x) {
    auto it = std::lower_bound(vertex_values.begin(), vertex_values.end(), x);
    return it == vertex_values.begin() ? none : *(it - 1);
  };
  auto next_value = [&](double x) {
    auto it = std::upper_bound(vertex_values.begin(), vertex_values.end(), x);
    return it == vertex_values.end() ? none : *it;
  };
  auto is_vertex_value = [&](double x) {
    return std::binary_search(vertex_values.begin(), vertex_values.end(), x);
  };

  std::vector<LevelSpec> specs;
  const int n = options.num_levels;
  for (int i = 1; i < n; ++i) {
    double c = fmin + range * static_cast<double>(i) / n;
    if (is_vertex_value(c)) {
      // Off the vertex values, or points would sit on vertices: down by a hair, never past the next lower
      // vertex value (there is one: c > fmin, and fmin is a vertex value).
      c -= std::min(0.5 * (c - prev_value(c)), 1e-6 * range);
    }
    specs.push_back({c, i, -1});
  }
  if (options.include_critical_levels) {
    double last_saddle_value = none;
    for (const CriticalVertex& cv : g.critical.critical) {
      if (cv.type != CriticalType::saddle) continue;
      if (cv.value == last_saddle_value) continue;  // tied saddles share their levels
      last_saddle_value = cv.value;
      const double offset = options.critical_level_offset * range;
      const double p = prev_value(cv.value), q = next_value(cv.value);
      if (!std::isnan(p)) specs.push_back({cv.value - std::min(offset, 0.5 * (cv.value - p)), -1, cv.vertex});
      if (!std::isnan(q)) specs.push_back({cv.value + std::min(offset, 0.5 * (q - cv.value)), -1, cv.vertex});
    }
  }
  std::sort(specs.begin(), specs.end(), [](const LevelSpec& a, const LevelSpec& b) {
    return a.value < b.value || (a.value == b.value && a.uniform_index > b.uniform_index);
  });
  // Equal values are one level (the uniform index wins, sorted first); levels outside (fmin, fmax] are empty.
  std::vector<double> values;
  for (const LevelSpec& s : specs) {
    if (!(s.value > fmin && s.value <= fmax)) continue;
    if (!values.empty() && values.back() == s.value) continue;
    values.push_back(s.value);
    ReebLevel level;
    level.value = s.value;
    level.uniform_index = s.uniform_index;
    level.saddle_vertex = s.saddle_vertex;
    g.levels.push_back(std::move(level));
  }
  const int nl = static_cast<int>(values.size());
  reporter.progress("reeb graph", 0.1);

  // ---- Isocurves -----------------------------------------------------------------------------------------
  {
    std::vector<std::vector<Isocurve>> curves = level_sets(mesh, f, values, H, K);
    for (int i = 0; i < nl; ++i) g.levels[i].curves = std::move(curves[i]);
  }
  reporter.progress("reeb graph", 0.5);

  // ---- Band components -----------------------------------------------------------------------------------
  // Band j lies between levels j-1 and j; a value x is in band j when values[j-1] <= x < values[j] (the tie
  // rule of level_sets: x == c is above c). Entry (t, j) of face t for band j is numbered face-major.
  // band_of is monotone, so the bands of a face or an edge follow from those of its vertices.
  auto band_of = [&](double x) {
    return static_cast<int>(std::upper_bound(values.begin(), values.end(), x) - values.begin());
  };
  std::vector<int> vband(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (!std::isnan(f[v])) vband[v] = band_of(f[v]);
  std::vector<int> face_offset(nf + 1, 0), face_band(nf, 0);
  for (int t = 0; t < nf; ++t) {
    int span = 0;
    if (present[t]) {
      const int a = vband[F(t, 0)], b = vband[F(t, 1)], c = vband[F(t, 2)];
      face_band[t] = std::min({a, b, c});
      span = std::max({a, b, c}) - face_band[t] + 1;
    }
    face_offset[t + 1] = face_offset[t] + span;
  }
  auto entry = [&](int t, int band) { return face_offset[t] + band - face_band[t]; };
  UnionFind uf(face_offset[nf]);
  const Eigen::MatrixX2i& E = mesh.E();
  const Eigen::MatrixX2i& EF = mesh.EF();
  const int ne = mesh.num_edges();
  std::vector<char> boundary_like(ne, 0);
  for (int e : mesh.non_manifold_edges()) boundary_like[e] = 1;
  for (int e = 0; e < ne; ++e) {
    const int t0 = EF(e, 0), t1 = EF(e, 1);
    const bool p0 = t0 >= 0 && present[t0], p1 = t1 >= 0 && present[t1];
    if (!(p0 && p1)) {
      boundary_like[e] = p0 || p1;
      continue;
    }
    const int a = vband[E(e, 0)], b = vband[E(e, 1)];
    for (int j = std::min(a, b); j <= std::max(a, b); ++j) uf.unite(entry(t0, j), entry(t1, j));
  }
  // Faces beyond the first two on a non-manifold edge, so that the band stays connected through them.
  const auto& vf_off = mesh.vf_offset();
  const auto& vf = mesh.vf_index();
  for (int e : mesh.non_manifold_edges()) {
    const int a = E(e, 0), b = E(e, 1);
    if (std::isnan(f[a]) || std::isnan(f[b])) continue;
    const int j0 = std::min(vband[a], vband[b]), j1 = std::max(vband[a], vband[b]);
    int anchor = -1;
    for (int i = vf_off[a]; i < vf_off[a + 1]; ++i) {
      const int t = vf[i];
      if (!present[t] || (F(t, 0) != b && F(t, 1) != b && F(t, 2) != b)) continue;
      if (anchor < 0)
        anchor = t;
      else
        for (int j = j0; j <= j1; ++j) uf.unite(entry(anchor, j), entry(t, j));
    }
  }
  // The faces around a vertex meet at the vertex itself (this also joins the fans of a pinched vertex).
  std::vector<int> vertex_face(nv, -1);
  for (int v = 0; v < nv; ++v) {
    if (std::isnan(f[v])) continue;
    const int j = vband[v];
    for (int i = vf_off[v]; i < vf_off[v + 1]; ++i) {
      const int t = vf[i];
      if (!present[t]) continue;
      if (vertex_face[v] < 0)
        vertex_face[v] = t;
      else
        uf.unite(entry(vertex_face[v], j), entry(t, j));
    }
  }
  // Dense component ids.
  std::vector<int> comp_of_root(face_offset[nf], -1);
  std::vector<BandComponent> comps;
  auto component = [&](int t, int band) {
    const int r = uf.find(entry(t, band));
    if (comp_of_root[r] < 0) {
      comp_of_root[r] = static_cast<int>(comps.size());
      comps.emplace_back();
      comps.back().band = band;
    }
    return comp_of_root[r];
  };
  for (int e = 0; e < ne; ++e) {
    if (!boundary_like[e]) continue;
    const int a = vband[E(e, 0)], b = vband[E(e, 1)];
    if (a < 0 || b < 0) continue;
    const int t = EF(e, 0) >= 0 && present[EF(e, 0)] ? EF(e, 0) : EF(e, 1);
    if (t < 0 || !present[t]) continue;
    for (int j = std::min(a, b); j <= std::max(a, b); ++j) comps[component(t, j)].touches_boundary = true;
  }
  for (const CriticalVertex& cv : g.critical.critical) {
    const int v = cv.vertex;
    if (vertex_face[v] < 0) continue;
    BandComponent& c = comps[component(vertex_face[v], vband[v])];
    if (cv.type == CriticalType::saddle)
      c.saddles.push_back(v);
    else
      c.extrema.push_back(v);
    c.euler += g.critical.index(v);
  }
  for (int v = 0; v < nv; ++v)
    if (vertex_face[v] >= 0 && g.critical.on_boundary[v])
      comps[component(vertex_face[v], vband[v])].touches_boundary = true;

  // ---- Nodes and arcs ------------------------------------------------------------------------------------
  for (int i = 0; i < nl; ++i) {
    ReebLevel& level = g.levels[i];
    for (int c = 0; c < static_cast<int>(level.curves.size()); ++c) {
      ReebNode node;
      node.kind = ReebNodeKind::isocurve;
      node.level = i;
      node.curve = c;
      node.position = level.curves[c].center;
      node.value = level.value;
      level.nodes.push_back(static_cast<int>(g.nodes.size()));
      g.nodes.push_back(node);
      // Level i is the ceiling of band i and the floor of band i + 1.
      const int t = level.curves[c].faces.front();
      comps[component(t, i)].ceiling_nodes.push_back(level.nodes.back());
      comps[component(t, i + 1)].floor_nodes.push_back(level.nodes.back());
    }
  }
  auto add_arc = [&](int a, int b) {
    const bool a_lower =
        g.nodes[a].value < g.nodes[b].value || (g.nodes[a].value == g.nodes[b].value && a <= b);
    g.arcs.push_back(a_lower ? ReebArc{a, b} : ReebArc{b, a});
  };
  // Boundary loops lying wholly in one band: the leaf of an extremum on them goes to their centroid.
  std::vector<int> vertex_loop(nv, -1);
  const auto& loops = mesh.boundary_loops();
  for (int l = 0; l < static_cast<int>(loops.size()); ++l)
    for (int v : loops[l]) vertex_loop[v] = l;
  auto leaf_position = [&](int v, int band) -> Eigen::Vector3d {
    const int l = vertex_loop[v];
    if (l < 0) return V.row(v).transpose();
    const std::vector<int>& loop = loops[l];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double length = 0.0;
    for (size_t k = 0; k < loop.size(); ++k) {
      const int a = loop[k], b = loop[(k + 1) % loop.size()];
      if (vband[a] != band) return V.row(v).transpose();
      const double len = (V.row(a) - V.row(b)).norm();
      sum += 0.5 * len * (V.row(a) + V.row(b)).transpose();
      length += len;
    }
    return length > 0.0 ? Eigen::Vector3d(sum / length) : Eigen::Vector3d(V.row(v).transpose());
  };
  auto add_leaf = [&](int v, int band) {
    ReebNode node;
    node.kind = g.critical.type[v] == CriticalType::minimum ? ReebNodeKind::minimum : ReebNodeKind::maximum;
    node.vertex = v;
    node.band = band;
    node.position = leaf_position(v, band);
    node.value = f[v];
    g.nodes.push_back(node);
    return static_cast<int>(g.nodes.size()) - 1;
  };
  int junctions = 0, hidden_bands = 0, unchecked_bands = 0;
  std::string first_hidden, first_unchecked;
  for (const BandComponent& c : comps) {
    const int m = static_cast<int>(c.floor_nodes.size()), k = static_cast<int>(c.ceiling_nodes.size());
    const int x = static_cast<int>(c.extrema.size());
    // A closed band component of genus 0 with m + k holes has chi = 2 - m - k; less means hidden handles.
    const int hidden = c.touches_boundary ? 0 : std::max(0, 2 - m - k - c.euler) / 2;
    if (hidden == 0 && x == 0 && m == 1) {
      for (int u : c.ceiling_nodes) add_arc(c.floor_nodes[0], u);
      continue;
    }
    if (hidden == 0 && x == 0 && k == 1) {
      for (int l : c.floor_nodes) add_arc(l, c.ceiling_nodes[0]);
      continue;
    }
    std::vector<int> attach(c.floor_nodes);
    attach.insert(attach.end(), c.ceiling_nodes.begin(), c.ceiling_nodes.end());
    for (int v : c.extrema) attach.push_back(add_leaf(v, c.band));
    if (hidden == 0 && attach.size() <= 2) {
      if (attach.size() == 2) add_arc(attach[0], attach[1]);
      continue;
    }
    ReebNode node;
    node.kind = ReebNodeKind::junction;
    node.band = c.band;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double value = 0.0;
    if (!c.saddles.empty()) {
      node.vertex = c.saddles.front();
      for (int v : c.saddles) p += V.row(v).transpose(), value += f[v];
      p /= static_cast<double>(c.saddles.size());
      value /= static_cast<double>(c.saddles.size());
    } else if (!attach.empty()) {
      for (int a : attach) p += g.nodes[a].position, value += g.nodes[a].value;
      p /= static_cast<double>(attach.size());
      value /= static_cast<double>(attach.size());
    }
    node.position = p;
    node.value = value;
    const int id = static_cast<int>(g.nodes.size());
    g.nodes.push_back(node);
    ++junctions;
    for (int a : attach) add_arc(a, id);
    for (int h = 0; h < hidden; ++h) g.arcs.push_back({id, id});
    const double lo = c.band > 0 ? values[c.band - 1] : fmin, hi = c.band < nl ? values[c.band] : fmax;
    const std::string where = "between the levels " + std::to_string(lo) + " and " + std::to_string(hi);
    // On the border chi does not reveal handles: with several critical vertices here, loops inside this
    // component cannot be checked. (A single critical vertex is one event, exact as it is.)
    if (c.touches_boundary && c.saddles.size() + c.extrema.size() > 1) {
      if (unchecked_bands++ == 0) first_unchecked = where;
    }
    if (hidden > 0) {
      g.unresolved_loops += hidden;
      if (hidden_bands++ == 0) first_hidden = where;
    }
  }
  if (hidden_bands > 0)
    reporter.warn(
        "reeb graph: " + std::to_string(g.unresolved_loops) + " handle(s) in " +
        std::to_string(hidden_bands) + " band(s) (first " + first_hidden +
        ") lie between two consecutive levels and are drawn as self-loops at a junction node; raise "
        "num_levels or keep include_critical_levels to resolve them");
  if (unchecked_bands > 0)
    reporter.warn("reeb graph: " + std::to_string(unchecked_bands) +
                  " band component(s) at the mesh boundary "
                  "(first " +
                  first_unchecked +
                  ") hold several critical vertices that the levels do not "
                  "separate; each is one junction node and loops inside it, if any, are not detected; raise "
                  "num_levels or keep include_critical_levels");
  reporter.progress("reeb graph", 0.9);

  // ---- Summary -------------------------------------------------------------------------------------------
  const int nn = static_cast<int>(g.nodes.size());
  g.adjacency.assign(nn, {});
  UnionFind node_uf(nn);
  for (int a = 0; a < static_cast<int>(g.arcs.size()); ++a) {
    g.adjacency[g.arcs[a].lower].push_back(a);
    g.adjacency[g.arcs[a].upper].push_back(a);
    node_uf.unite(g.arcs[a].lower, g.arcs[a].upper);
  }
  for (int v = 0; v < nn; ++v) {
    if (g.valence(v) != 2) g.key_nodes.push_back(v);
    g.num_components += node_uf.find(v) == v;
  }
  g.num_loops = static_cast<int>(g.arcs.size()) - nn + g.num_components;
  reporter.debug("reeb graph: " + std::to_string(nl) + " levels, " + std::to_string(nn) + " nodes (" +
                 std::to_string(junctions) + " junctions), " + std::to_string(g.arcs.size()) + " arcs, " +
                 std::to_string(g.key_nodes.size()) + " key nodes, " + std::to_string(g.num_loops) +
                 " loop(s)");
  reporter.progress("reeb graph", 1.0);
  return g;
}

std::vector<ReebBranch> reeb_branches(const ReebGraph& g) {
  const int na = static_cast<int>(g.arcs.size());
  std::vector<char> used(na, 0);
  std::vector<ReebBranch> out;
  auto orient = [&](ReebBranch& b) {
    const int first = b.nodes.front(), last = b.nodes.back();
    if (g.nodes[first].value > g.nodes[last].value ||
        (g.nodes[first].value == g.nodes[last].value && first > last)) {
      std::reverse(b.nodes.begin(), b.nodes.end());
      std::reverse(b.arcs.begin(), b.arcs.end());
    }
  };
  // Follows arcs from `start` through valence-2 nodes until a key node (or back to `start`).
  auto follow = [&](int start, int arc) {
    ReebBranch b;
    b.nodes.push_back(start);
    int cur = start;
    while (true) {
      used[arc] = 1;
      const int next = g.opposite(arc, cur);
      b.arcs.push_back(arc);
      b.nodes.push_back(next);
      if (g.valence(next) != 2 || next == start) break;
      const auto& adj = g.adjacency[next];
      const int next_arc = adj[0] == arc ? adj[1] : adj[0];
      if (used[next_arc]) break;
      cur = next;
      arc = next_arc;
    }
    return b;
  };
  for (int k : g.key_nodes) {
    if (g.valence(k) == 0) {
      ReebBranch b;
      b.nodes.push_back(k);
      out.push_back(std::move(b));
      continue;
    }
    for (int a : g.adjacency[k]) {
      if (used[a]) continue;
      ReebBranch b = follow(k, a);
      orient(b);
      out.push_back(std::move(b));
    }
  }
  // Arcs left over form cycles without key nodes.
  for (int a = 0; a < na; ++a) {
    if (used[a]) continue;
    ReebBranch b = follow(g.arcs[a].lower, a);
    b.cycle = true;
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace hskel
