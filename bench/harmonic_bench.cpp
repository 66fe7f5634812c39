// Per-stage cost of the foundation on real poses (issue 2 "Speed"): operators, Poisson factor+solve,
// extremities (heat geodesics), harmonic factor+solve, and the whole harmonic_field call.
// Shapes: the Sumner horse reference pose (8431 V / 16843 F) and, with CGAL, the same pose isotropically
// remeshed to ~20k triangles (the paper's Table 1 size: 119 s for 16 poses = 7.4 s per pose).
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "hskel/geometry/heat_geodesic.h"
#include "hskel/harmonic/harmonic_field.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel {
namespace {

const char* kHorse = "sumner-deftransfer/horse-poses/horse-poses.obj";

// The horse's nose: in this data set y is up and +z is forward, so the nose is the vertex of largest z
// (vertex 5229 of the original file, at x ~ 0 on the symmetry plane).
int horse_nose(const Mesh& m) {
  int best = 0;
  m.V().col(2).maxCoeff(&best);
  return best;
}

const Mesh* horse(int which) {
  const Mesh* m = bench::shared_mesh(kHorse);
  if (!m || which == 0) return m;
#ifdef HSKEL_HAVE_CGAL
  static std::unique_ptr<Mesh> remeshed;
  if (!remeshed) {
    IsotropicRemeshOptions o;
    // ~20k triangles: edge length l with area ~ F * sqrt(3)/4 l^2.
    o.target_edge_length = std::sqrt(4.0 * m->area() / (std::sqrt(3.0) * 20000.0));
    remeshed = std::make_unique<Mesh>(isotropic_remesh(*m, o));
  }
  return remeshed.get();
#else
  return nullptr;
#endif
}

bool setup(benchmark::State& state, const Mesh*& m) {
  m = horse(static_cast<int>(state.range(0)));
  if (!m) {
    state.SkipWithError("shared data or CGAL missing");
    return false;
  }
  state.counters["faces"] = m->num_faces();
  return true;
}

void BM_Operators(benchmark::State& state) {
  const Mesh* m;
  if (!setup(state, m)) return;
  for (auto _ : state) benchmark::DoNotOptimize(mesh_operators(*m));
}

void BM_PoissonFactorSolve(benchmark::State& state) {
  const Mesh* m;
  if (!setup(state, m)) return;
  const MeshOperators ops = mesh_operators(*m);
  const int source = horse_nose(*m);
  for (auto _ : state) benchmark::DoNotOptimize(poisson_field(*m, ops, source));
}

void BM_HeatGeodesicFactor(benchmark::State& state) {
  const Mesh* m;
  if (!setup(state, m)) return;
  const MeshOperators ops = mesh_operators(*m);
  for (auto _ : state) {
    // With the mesh's elimination order (computed by mesh_operators), as every pipeline stage builds it.
    HeatGeodesicSolver solver(*m, ops.triangulation, ops.L, ops.vertex_area, {}, &ops.elimination_order);
    benchmark::DoNotOptimize(&solver);
  }
}

void BM_HeatGeodesicQuery(benchmark::State& state) {
  const Mesh* m;
  if (!setup(state, m)) return;
  const MeshOperators ops = mesh_operators(*m);
  const HeatGeodesicSolver solver(*m, ops.triangulation, ops.L, ops.vertex_area, {}, &ops.elimination_order);
  const int source = horse_nose(*m);
  for (auto _ : state) benchmark::DoNotOptimize(solver.distance({source}));
}

void BM_HarmonicField(benchmark::State& state) {
  const Mesh* m;
  if (!setup(state, m)) return;
  const int source = horse_nose(*m);
  HarmonicFieldResult r;
  for (auto _ : state) r = harmonic_field(*m, source);
  state.counters["extremities"] = static_cast<double>(r.extremities.size());
  state.counters["s_operators"] = r.seconds_operators;
  state.counters["s_poisson"] = r.seconds_poisson;
  state.counters["s_extremities"] = r.seconds_extremities;
  state.counters["s_harmonic"] = r.seconds_harmonic;
}

// Arg 0: the horse as shipped; arg 1: remeshed to ~20k triangles (CGAL).
BENCHMARK(BM_Operators)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PoissonFactorSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HeatGeodesicFactor)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HeatGeodesicQuery)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HarmonicField)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hskel
