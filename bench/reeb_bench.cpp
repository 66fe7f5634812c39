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
#include "hskel/mesh/icosphere.h"
#include "hskel/mesh/mesh.h"
#include "hskel/reeb/critical_points.h"
#include "hskel/reeb/level_sets.h"
#include "hskel/reeb/reeb_graph.h"

namespace {

struct ReebBenchData {
  hskel::Mesh mesh = hskel::icosphere(5);  // 20480 faces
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
