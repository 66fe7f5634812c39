#include "hskel/harmonic/harmonic_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>

#include "hskel/core/error.h"
#include "hskel/geometry/cotan_laplacian.h"
#include "hskel/geometry/curvature.h"
#include "hskel/geometry/mass_matrix.h"
#include "hskel/geometry/persistent_maxima.h"
#include "hskel/mesh/refine_near.h"

namespace hskel {
namespace {

using Clock = std::chrono::steady_clock;
// Value change across a constraint disc (see the header).
constexpr double kDiscSlope = 1e-9;
// Edges are refined within this many constraint radii of a disc's centre (HarmonicFieldOptions::constraint_max_edge).
constexpr double kRefineReach = 1.5;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void check_source(const Mesh& mesh, int source) {
  if (source < 0 || source >= mesh.num_vertices())
    throw InvalidInput("source vertex " + std::to_string(source) + " is out of range [0, " +
                       std::to_string(mesh.num_vertices()) + ")");
  if (mesh.vertex_component()[source] < 0)
    throw InvalidInput("source vertex " + std::to_string(source) + " belongs to no face");
}

// Fixed set: the given vertices plus every vertex outside the source's component (pinned to 0, reported
// as NaN afterwards), so that the constrained Laplacian is definite.
std::vector<int> vertices_outside(const Mesh& mesh, int component) {
  std::vector<int> out;
  for (int i = 0; i < mesh.num_vertices(); ++i)
    if (mesh.vertex_component()[i] != component) out.push_back(i);
  return out;
}

void mark_outside_nan(const Mesh& mesh, int component, Eigen::VectorXd& x) {
  for (int i = 0; i < mesh.num_vertices(); ++i)
    if (mesh.vertex_component()[i] != component) x[i] = std::numeric_limits<double>::quiet_NaN();
}

// L f = 0 with every constraint held on its disc of `mesh` (checked by the caller).
Eigen::VectorXd solve_harmonic(const Mesh& mesh, const Eigen::SparseMatrix<double>& L, int source,
                               const std::vector<Extremity>& constraints, const HarmonicFieldOptions& options,
                               const Eigen::VectorXi* elimination_order) {
  const int comp = mesh.vertex_component()[source];
  std::vector<int> owner(mesh.num_vertices(), -2);  // -2 free, -1 outside/source (value 0), k: constraint k
  for (int v : vertices_outside(mesh, comp)) owner[v] = -1;
  const double radius = options.constraint_radius * std::sqrt(mesh.area());
  const double scale = kDiscSlope / std::max(radius, 1e-300);
  // The constraint vertices themselves first, so that overlapping discs never swallow a centre.
  std::vector<double> offset(mesh.num_vertices(), 0.0);
  owner[source] = -1;
  for (size_t k = 0; k < constraints.size(); ++k) owner[constraints[k].vertex] = static_cast<int>(k);
  for (const auto& [v, d] : constraint_disc(mesh, source, radius))
    if (owner[v] == -2) owner[v] = -1, offset[v] = scale * d;
  for (size_t k = 0; k < constraints.size(); ++k)
    for (const auto& [v, d] : constraint_disc(mesh, constraints[k].vertex, radius))
      if (owner[v] == -2) owner[v] = static_cast<int>(k), offset[v] = -scale * d;
  std::vector<int> fixed;
  std::vector<double> value;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (owner[v] == -2) continue;
    fixed.push_back(v);
    value.push_back((owner[v] >= 0 ? constraints[owner[v]].value : 0.0) + offset[v]);
  }
  Eigen::VectorXd f = CholeskySolver(L, fixed, options.solver, elimination_order)
                          .solve(Eigen::VectorXd(), Eigen::Map<const Eigen::VectorXd>(value.data(), value.size()));
  mark_outside_nan(mesh, comp, f);
  return f;
}

}  // namespace

bool HarmonicFieldOptions::is_valid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(min_persistence >= 0.0 && min_persistence < 1.0)) return fail("min_persistence must be in [0, 1)");
  if (!(cluster_radius >= 0.0)) return fail("cluster_radius must be >= 0");
  if (!(symmetry_tolerance >= 0.0 && symmetry_tolerance < 1.0)) return fail("symmetry_tolerance must be in [0, 1)");
  if (!(geodesic.t_factor > 0.0)) return fail("geodesic.t_factor must be > 0");
  if (!(constraint_radius >= 0.0 && constraint_radius < 0.5)) return fail("constraint_radius must be in [0, 0.5)");
  if (!(constraint_max_edge == 0.0 || (constraint_max_edge >= 0.05 && constraint_max_edge <= 10.0)))
    return fail("constraint_max_edge must be 0 (off) or in [0.05, 10]");
  return true;
}

MeshOperators mesh_operators(const Mesh& mesh) {
  MeshOperators ops;
  ops.triangulation = intrinsic_delaunay(mesh);
  ops.L = cotan_laplacian(ops.triangulation, mesh.num_vertices());
  ops.vertex_area = vertex_areas(mesh);
  ops.mean_curvature = mean_curvature(mesh, cotan_laplacian(mesh), ops.vertex_area);
  ops.gaussian_curvature = gaussian_curvature(mesh, ops.vertex_area);
  ops.elimination_order = elimination_order(ops.L);
  return ops;
}

std::vector<std::pair<int, double>> constraint_disc(const Mesh& mesh, int center, double radius) {
  // Dijkstra along edges, stopped at the radius.
  std::vector<std::pair<int, double>> out;
  std::map<int, double> dist{{center, 0.0}};
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> q;
  q.push({0.0, center});
  std::set<int> done;
  while (!q.empty()) {
    const auto [d, v] = q.top();
    q.pop();
    if (done.count(v)) continue;
    done.insert(v);
    out.emplace_back(v, d);
    for (int k = mesh.vv_offset()[v]; k < mesh.vv_offset()[v + 1]; ++k) {
      const int u = mesh.vv_index()[k];
      const double du = d + (mesh.V().row(u) - mesh.V().row(v)).norm();
      if (du > radius) continue;
      auto it = dist.find(u);
      if (it == dist.end() || du < it->second) {
        dist[u] = du;
        q.push({du, u});
      }
    }
  }
  return out;
}

Eigen::VectorXd poisson_field(const Mesh& mesh, const MeshOperators& ops, int source,
                              const HarmonicFieldOptions& options,
                              std::shared_ptr<const CholeskySolver>* factorisation) {
  check_source(mesh, source);
  const int comp = mesh.vertex_component()[source];
  std::vector<int> fixed = vertices_outside(mesh, comp);
  const double radius = options.constraint_radius * std::sqrt(ops.vertex_area.sum());
  const size_t outside = fixed.size();
  const auto disc = constraint_disc(mesh, source, radius);
  for (const auto& [v, d] : disc) fixed.push_back(v);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<int>(fixed.size()));
  for (size_t i = 0; i < disc.size(); ++i) values[outside + i] = kDiscSlope * disc[i].second / std::max(radius, 1e-300);
  const Eigen::VectorXd rhs = ops.vertex_area.cwiseProduct(ops.mean_curvature);
  auto solver = std::make_shared<const CholeskySolver>(ops.L, fixed, options.solver, &ops.elimination_order);
  Eigen::VectorXd p = solver->solve(rhs, values);
  if (factorisation) *factorisation = solver;
  mark_outside_nan(mesh, comp, p);
  return p;
}

std::vector<Extremity> find_extremities(const Mesh& mesh, const MeshOperators& ops, const Eigen::VectorXd& p,
                                        int source, const Eigen::VectorXd& from_source,
                                        const HarmonicFieldOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("harmonic field options: " + why);
  check_source(mesh, source);
  const int comp = mesh.vertex_component()[source];
  if (p.size() != mesh.num_vertices()) throw InvalidInput("find_extremities: p must have one value per vertex");

  std::vector<PersistentMaximum> candidates;
  for (const auto& m : persistent_maxima(mesh, p, comp, options.min_persistence))
    if (m.vertex != source) candidates.push_back(m);

  if (from_source.size() != mesh.num_vertices())
    throw InvalidInput("find_extremities: from_source must have one value per vertex");
  const double radius = options.cluster_radius * std::sqrt(ops.vertex_area.sum());
  std::vector<Extremity> kept;
  std::vector<bool> covered(mesh.num_vertices(), false);  // within the cluster radius of a kept maximum
  for (const auto& [v, persistence] : candidates) {  // decreasing p
    if (covered[v]) continue;
    Extremity e;
    e.vertex = v;
    e.poisson = p[v];
    e.persistence = persistence;
    e.geodesic = from_source[v];
    kept.push_back(e);
    if (radius > 0.0)
      for (const auto& [u, d] : constraint_disc(mesh, v, radius)) covered[u] = true;
  }

  // Symmetry groups: sorted by geodesic distance to the source, a group holds the extremities within
  // symmetry_tolerance of its nearest member.
  std::vector<int> by_distance(kept.size());
  std::iota(by_distance.begin(), by_distance.end(), 0);
  std::sort(by_distance.begin(), by_distance.end(), [&](int a, int b) { return kept[a].geodesic < kept[b].geodesic; });
  int group = -1;
  double group_start = 0.0;
  for (int idx : by_distance) {
    if (group < 0 || kept[idx].geodesic - group_start > options.symmetry_tolerance * group_start) {
      ++group;
      group_start = kept[idx].geodesic;
    }
    kept[idx].symmetry_group = group;
  }
  assign_boundary_values(kept);
  return kept;
}

void assign_boundary_values(std::vector<Extremity>& extremities) {
  int groups = 0;
  for (const auto& e : extremities) {
    if (e.symmetry_group < 0) throw InvalidInput("assign_boundary_values: an extremity has no symmetry group");
    groups = std::max(groups, e.symmetry_group + 1);
  }
  std::vector<double> sum(groups, 0.0);
  std::vector<int> count(groups, 0);
  for (const auto& e : extremities) sum[e.symmetry_group] += e.poisson, ++count[e.symmetry_group];
  double vmax = 0.0;
  for (auto& e : extremities) {
    e.value = sum[e.symmetry_group] / count[e.symmetry_group];
    vmax = std::max(vmax, e.value);
  }
  if (!(vmax > 0.0))
    throw SolverFailure("the Poisson field has no positive maximum: is the mesh oriented outward (check the "
                        "face winding) and is the source on a protrusion?");
  for (auto& e : extremities) e.value /= vmax;
}

Eigen::VectorXd harmonic_function(const Mesh& mesh, const Eigen::SparseMatrix<double>& L, int source,
                                  const std::vector<Extremity>& constraints, const HarmonicFieldOptions& options,
                                  const Eigen::VectorXi* elimination_order) {
  check_source(mesh, source);
  if (constraints.empty()) throw InvalidInput("harmonic function: no boundary constraint besides the source");
  const int comp = mesh.vertex_component()[source];
  for (const auto& c : constraints) {
    if (c.vertex < 0 || c.vertex >= mesh.num_vertices() || mesh.vertex_component()[c.vertex] != comp)
      throw InvalidInput("harmonic function: constraint vertex " + std::to_string(c.vertex) +
                         " is not on the source's component");
    if (c.vertex == source) throw InvalidInput("harmonic function: a constraint is at the source vertex");
  }
  if (options.constraint_radius > 0.0 && options.constraint_max_edge > 0.0) {
    // Where the mesh is coarser than the discs, f is solved on a copy refined around their centres (the header)
    // and read back at the mesh's own vertices, which the refinement keeps in place and in order.
    const double radius = options.constraint_radius * std::sqrt(mesh.area());
    std::vector<int> centres{source};
    for (const auto& c : constraints) centres.push_back(c.vertex);
    const RefinedMesh fine =
        refine_near(mesh, centres, kRefineReach * radius, options.constraint_max_edge * radius);
    if (fine.added > 0) {
      const Eigen::SparseMatrix<double> fine_L =
          cotan_laplacian(intrinsic_delaunay(fine.mesh), fine.mesh.num_vertices());
      return solve_harmonic(fine.mesh, fine_L, source, constraints, options, nullptr).head(mesh.num_vertices());
    }
  }
  return solve_harmonic(mesh, L, source, constraints, options, elimination_order);
}

HarmonicFieldResult harmonic_field(const Mesh& mesh, int source, const HarmonicFieldOptions& options,
                                   const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("harmonic field options: " + why);
  check_source(mesh, source);
  HarmonicFieldResult r;
  r.source = source;
  auto t0 = Clock::now();
  r.operators = mesh_operators(mesh);
  r.seconds_operators = seconds_since(t0);
  if (mesh.num_components() > 1) {
    const int comp = mesh.vertex_component()[source];
    int outside = 0;
    for (int c : mesh.vertex_component()) outside += c != comp;
    reporter.warn("the mesh has " + std::to_string(mesh.num_components()) + " connected components; the field is " +
                  "computed on the source's component only (" + std::to_string(outside) +
                  " other vertices get NaN)");
  }
  reporter.progress("harmonic", 0.25);

  t0 = Clock::now();
  std::shared_ptr<const CholeskySolver> poisson_solver;
  r.poisson = poisson_field(mesh, r.operators, source, options, &poisson_solver);
  r.seconds_poisson = seconds_since(t0);
  reporter.progress("harmonic", 0.5);

  t0 = Clock::now();
  // The heat method's Poisson step reuses the Poisson field's factorisation (L with the source disc fixed):
  // one factorisation fewer; distances are then measured from the disc, a constant offset of at most its
  // radius, which neither the clustering nor the symmetry test notices.
  HeatGeodesicOptions go = options.geodesic;
  go.own_poisson_solver = false;
  const HeatGeodesicSolver geodesic(mesh, r.operators.triangulation, r.operators.L, r.operators.vertex_area, go,
                                    &r.operators.elimination_order);
  const Eigen::VectorXd from_source = geodesic.distance_with(*poisson_solver, {source});
  r.extremities = find_extremities(mesh, r.operators, r.poisson, source, from_source, options);
  r.seconds_extremities = seconds_since(t0);
  int groups = 0;
  for (const auto& e : r.extremities) groups = std::max(groups, e.symmetry_group + 1);
  reporter.info(std::to_string(r.extremities.size()) + " extremities in " + std::to_string(groups) +
                " symmetry groups");
  reporter.progress("harmonic", 0.75);

  t0 = Clock::now();
  r.f = harmonic_function(mesh, r.operators.L, source, r.extremities, options, &r.operators.elimination_order);
  r.seconds_harmonic = seconds_since(t0);
  reporter.progress("harmonic", 1.0);
  return r;
}

}  // namespace hskel
