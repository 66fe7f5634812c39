// Timing of SPEC stage 4 (Reeb graph) at the paper's working size: an icosphere subdivided to 20480 faces
// (the horse of Table 1 has 20k triangles per pose), f = z normalised to [0, 1], 200 uniform levels plus the
// critical levels. Registrations only: main() comes from bench_main.cpp.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "hskel/geometry/curvature.h"
#include "hskel/mesh/mesh.h"
#include "hskel/reeb/critical_points.h"
#include "hskel/reeb/level_sets.h"
#include "hskel/reeb/reeb_graph.h"

namespace {

hskel::Mesh bench_icosphere(int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> nf;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      nf.push_back({tri[0], a, c});
      nf.push_back({tri[1], b, a});
      nf.push_back({tri[2], c, b});
      nf.push_back({a, b, c});
    }
    f = std::move(nf);
  }
  Eigen::MatrixX3d V(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) V.row(i) = v[i].transpose();
  Eigen::MatrixX3i F(f.size(), 3);
  for (size_t i = 0; i < f.size(); ++i) F.row(i) = f[i].transpose();
  return hskel::Mesh(V, F);
}

struct ReebBenchData {
  hskel::Mesh mesh = bench_icosphere(5);  // 20480 faces
  Eigen::VectorXd f, H, K;
  ReebBenchData() {
    f = (mesh.V().col(2).array() + 1.0) / 2.0;
    H = hskel::mean_curvature(mesh);
    K = hskel::gaussian_curvature(mesh);
  }
};

const ReebBenchData& data() {
  static const ReebBenchData d;
  return d;
}

void BM_ReebGraph200Levels(benchmark::State& state) {
  const ReebBenchData& d = data();
  for (auto _ : state) {
    hskel::ReebGraph g = hskel::reeb_graph(d.mesh, d.f, d.H, d.K);
    benchmark::DoNotOptimize(g.nodes.data());
  }
  state.counters["faces"] = d.mesh.num_faces();
}
BENCHMARK(BM_ReebGraph200Levels)->Unit(benchmark::kMillisecond);

void BM_LevelSets200(benchmark::State& state) {
  const ReebBenchData& d = data();
  std::vector<double> values;
  for (int i = 1; i < 200; ++i) values.push_back(i / 200.0 + 1e-7);
  for (auto _ : state) {
    auto curves = hskel::level_sets(d.mesh, d.f, values, d.H, d.K);
    benchmark::DoNotOptimize(curves.data());
  }
}
BENCHMARK(BM_LevelSets200)->Unit(benchmark::kMillisecond);

void BM_CriticalVertices(benchmark::State& state) {
  const ReebBenchData& d = data();
  for (auto _ : state) {
    hskel::CriticalVertices c = hskel::critical_vertices(d.mesh, d.f);
    benchmark::DoNotOptimize(c.critical.data());
  }
}
BENCHMARK(BM_CriticalVertices)->Unit(benchmark::kMillisecond);

}  // namespace
