#include "test_support.h"

#include "hskel/mesh/icosphere.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/remesh/isotropic_remesh.h"
#endif

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <random>
#include <stdexcept>
#include <vector>

namespace hskel::test {

Mesh icosphere(int subdivisions, double radius) { return ::hskel::icosphere(subdivisions, radius); }

const SyntheticFigure& cached_synthetic_figure(int num_poses, double cell_size, unsigned seed) {
  static std::mutex mutex;
  static std::map<std::tuple<int, double, unsigned>, std::unique_ptr<SyntheticFigure>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{num_poses, cell_size, seed}];
  if (!slot) {
    SyntheticFigureOptions o;
    o.num_poses = num_poses;
    o.cell_size = cell_size;
    o.seed = seed;
    slot = std::make_unique<SyntheticFigure>(synthetic_figure(o));
  }
  return *slot;
}

Mesh open_cylinder(double radius, double height, int segments, int rings) {
  Eigen::MatrixX3d V((rings + 1) * segments, 3);
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      // Offset every other ring by half a segment for well-shaped triangles.
      const double a = 2.0 * M_PI * (s + 0.5 * (r % 2)) / segments;
      V.row(r * segments + s) << radius * std::cos(a), radius * std::sin(a), height * r / rings;
    }
  Eigen::MatrixX3i F(2 * rings * segments, 3);
  int k = 0;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const int a = r * segments + s, b = r * segments + (s + 1) % segments;
      const int c = (r + 1) * segments + s, d = (r + 1) * segments + (s + 1) % segments;
      if (r % 2 == 0) {
        F.row(k++) << a, b, c;
        F.row(k++) << b, d, c;
      } else {
        F.row(k++) << a, d, c;
        F.row(k++) << a, b, d;
      }
    }
  return Mesh(V, F);
}

Mesh torus(double R, double r, int major_segments, int minor_segments) {
  Eigen::MatrixX3d V(major_segments * minor_segments, 3);
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j) {
      const double u = 2.0 * M_PI * i / major_segments, w = 2.0 * M_PI * j / minor_segments;
      V.row(i * minor_segments + j) << (R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u),
          r * std::sin(w);
    }
  Eigen::MatrixX3i F(2 * major_segments * minor_segments, 3);
  int k = 0;
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j) {
      const int i1 = (i + 1) % major_segments, j1 = (j + 1) % minor_segments;
      const int a = i * minor_segments + j, b = i1 * minor_segments + j;
      const int c = i1 * minor_segments + j1, d = i * minor_segments + j1;
      F.row(k++) << a, b, c;
      F.row(k++) << a, c, d;
    }
  return Mesh(V, F);
}

std::vector<Eigen::Vector3d> turned_path(const std::vector<std::pair<int, double>>& turns, int positions) {
  std::vector<Eigen::Vector3d> p{Eigen::Vector3d::Zero()};
  double heading = 0.0;
  for (int q = 1; q < positions; ++q) {
    for (const auto& [at, degrees] : turns)
      if (q - 1 == at) heading += degrees * M_PI / 180.0;
    p.push_back(p.back() + 0.01 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0));
  }
  return p;
}

std::vector<Eigen::Vector3d> bent_path(int bend, double degrees, int positions) {
  return turned_path({{bend, degrees}}, positions);
}

std::string shared_data(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(HSKEL_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

std::string temp_directory(const std::string& prefix) {
  static std::mt19937 rng(std::random_device{}());
  auto dir = std::filesystem::temp_directory_path() /
             (prefix + "-" + std::to_string(rng()) + "-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

#ifdef HSKEL_HAVE_CGAL
std::vector<Mesh> remesh_like_the_benchmark(const BenchmarkDataset& d, const std::vector<size_t>& picked,
                                            const std::vector<double>& factor) {
  if (factor.size() != picked.size()) throw std::invalid_argument("remesh_like_the_benchmark: one factor per pose");
  const int faces = d.remesh_faces > 0 ? d.remesh_faces : d.poses[0].num_faces();
  std::vector<Mesh> out;
  for (size_t i = 0; i < picked.size(); ++i) {
    const Mesh& m = d.poses[picked[i]];
    IsotropicRemeshOptions o;
    o.target_edge_length = factor[i] * 1.08 * std::sqrt(4.0 * m.area() / (std::sqrt(3.0) * faces));
    out.push_back(isotropic_remesh(m, o));
  }
  return out;
}
#endif

namespace {

void expect_same_solver(const CholeskySolverOptions& a, const CholeskySolverOptions& b) {
  EXPECT_EQ(a.backend, b.backend);
  EXPECT_EQ(a.cholmod_min_size, b.cholmod_min_size);
  EXPECT_EQ(a.singular_pivot_tolerance, b.singular_pivot_tolerance);
}

}  // namespace

void expect_same_options(const ExtractOptions& a, const ExtractOptions& b) {
  EXPECT_EQ(a.reference, b.reference);
  EXPECT_EQ(a.threads, b.threads);
  EXPECT_EQ(a.keep_geometry, b.keep_geometry);
  EXPECT_EQ(a.source.pose_sources, b.source.pose_sources);
  const auto &m = a.source.map, &n = b.source.map;
  EXPECT_EQ(m.farthest_samples, n.farthest_samples);
  EXPECT_EQ(m.tip_persistence, n.tip_persistence);
  EXPECT_EQ(m.quantiles, n.quantiles);
  EXPECT_EQ(m.tip_snap, n.tip_snap);
  EXPECT_EQ(m.tip_cluster_radius, n.tip_cluster_radius);
  EXPECT_EQ(m.pair_tolerance, n.pair_tolerance);
  EXPECT_EQ(m.head_radius, n.head_radius);
  EXPECT_EQ(m.pair_bulk_tolerance, n.pair_bulk_tolerance);
  EXPECT_EQ(m.retry_samples, n.retry_samples);
  EXPECT_EQ(m.midline_tolerance, n.midline_tolerance);
  EXPECT_EQ(m.end_radius, n.end_radius);
  EXPECT_EQ(m.bulk_radii, n.bulk_radii);
  EXPECT_EQ(m.refine_samples, n.refine_samples);
  EXPECT_EQ(m.refine_radius, n.refine_radius);
  EXPECT_EQ(m.candidate_samples, n.candidate_samples);
  EXPECT_EQ(m.candidate_fit_ratio, n.candidate_fit_ratio);
  EXPECT_EQ(a.source.correct_side, b.source.correct_side);
  EXPECT_EQ(a.source.retry, b.source.retry);
  const auto &h = a.constraints.harmonic, &g = b.constraints.harmonic;
  EXPECT_EQ(h.min_persistence, g.min_persistence);
  EXPECT_EQ(h.cluster_radius, g.cluster_radius);
  EXPECT_EQ(h.symmetry_tolerance, g.symmetry_tolerance);
  EXPECT_EQ(h.constraint_radius, g.constraint_radius);
  EXPECT_EQ(h.constraint_max_edge, g.constraint_max_edge);
  EXPECT_EQ(h.geodesic.t_factor, g.geodesic.t_factor);
  EXPECT_EQ(h.geodesic.own_poisson_solver, g.geodesic.own_poisson_solver);
  expect_same_solver(h.geodesic.solver, g.geodesic.solver);
  expect_same_solver(h.solver, g.solver);
  EXPECT_EQ(a.constraints.max_extremity_mismatch, b.constraints.max_extremity_mismatch);
  EXPECT_EQ(a.constraints.twin_groups, b.constraints.twin_groups);
  EXPECT_EQ(a.constraints.mirror_tolerance, b.constraints.mirror_tolerance);
  EXPECT_EQ(a.constraints.twin_distance_tolerance, b.constraints.twin_distance_tolerance);
  EXPECT_EQ(a.reeb.num_levels, b.reeb.num_levels);
  EXPECT_EQ(a.reeb.include_critical_levels, b.reeb.include_critical_levels);
  EXPECT_EQ(a.reeb.critical_level_offset, b.reeb.critical_level_offset);
  const auto &c = a.correspondence, &d = b.correspondence;
  EXPECT_EQ(c.curvature_window, d.curvature_window);
  EXPECT_EQ(c.limb_sections, d.limb_sections);
  EXPECT_EQ(c.limb_section_step, d.limb_section_step);
  EXPECT_EQ(c.limb_saddle_offset, d.limb_saddle_offset);
  EXPECT_EQ(c.limb_growth, d.limb_growth);
  const auto &s = a.score, &t = b.score;
  EXPECT_EQ(s.curvature_change, t.curvature_change);
  EXPECT_EQ(s.curvature_outlier_poses, t.curvature_outlier_poses);
  EXPECT_EQ(s.curvature_smoothing, t.curvature_smoothing);
  EXPECT_EQ(s.smoothing, t.smoothing);
  EXPECT_EQ(s.articulation_weight, t.articulation_weight);
  EXPECT_EQ(s.articulation_window, t.articulation_window);
  EXPECT_EQ(s.articulation_tip_window, t.articulation_tip_window);
  EXPECT_EQ(s.articulation_scale_degrees, t.articulation_scale_degrees);
  EXPECT_EQ(s.end_margin, t.end_margin);
  EXPECT_EQ(s.end_margin_taper, t.end_margin_taper);
  EXPECT_EQ(s.pointed_tip_ratio, t.pointed_tip_ratio);
  EXPECT_EQ(a.detection.suppression, b.detection.suppression);
  EXPECT_EQ(a.detection.threshold, b.detection.threshold);
  const auto &p = a.placement, &q = b.placement;
  EXPECT_EQ(p.plateau_fraction, q.plateau_fraction);
  EXPECT_EQ(p.kink_reach, q.kink_reach);
  EXPECT_EQ(p.chain_reach, q.chain_reach);
  EXPECT_EQ(p.bone_exit_radii, q.bone_exit_radii);
  EXPECT_EQ(p.bone_exit_split_radii, q.bone_exit_split_radii);
  EXPECT_EQ(p.bone_exit_bend_range_degrees, q.bone_exit_bend_range_degrees);
  EXPECT_EQ(p.rigid_bend_degrees, q.rigid_bend_degrees);
  EXPECT_EQ(a.topology.branch_root_joints, b.topology.branch_root_joints);
  EXPECT_EQ(a.topology.junction_merge, b.topology.junction_merge);
  EXPECT_EQ(a.topology.junction_reach, b.topology.junction_reach);
  EXPECT_EQ(a.topology.angle_threshold_degrees, b.topology.angle_threshold_degrees);
  EXPECT_EQ(a.refine.enabled, b.refine.enabled);
  const auto &f = a.refine.fit, &e = b.refine.fit;
  EXPECT_EQ(f.lambda, e.lambda);
  EXPECT_EQ(f.max_iterations, e.max_iterations);
  EXPECT_EQ(f.function_tolerance, e.function_tolerance);
  EXPECT_EQ(f.max_points_per_curve, e.max_points_per_curve);
  EXPECT_EQ(f.max_curves_per_bone, e.max_curves_per_bone);
  EXPECT_EQ(f.num_threads, e.num_threads);
}

}  // namespace hskel::test
