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

}  // namespace hskel::test
