// Cost of the shape signature (paper §4.4) per shape of about 20k triangles (issue 37: under 0.2 s): the
// whole shape_signature call, with each automatic constraint method, and its stages as counters (seconds).
// Shapes: the Vlasic crane's first frame as shipped (10002 V / 20000 F) and, with CGAL, the Sumner horse
// reference pose with its holes closed and remeshed to about 20k triangles, as the retrieval benchmark does.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_support.h"
#include "hskel/signature/shape_signature.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel {
namespace {

const Mesh* shape(int which) {
  if (which == 0) return bench::shared_mesh("vlasic-mesh-animation/crane/mesh_0000.obj");
#ifdef HSKEL_HAVE_CGAL
  const Mesh* m = bench::shared_mesh("sumner-deftransfer/horse-poses/horse-poses.obj");
  if (!m) return nullptr;
  static std::unique_ptr<Mesh> remeshed;
  if (!remeshed) {
    IsotropicRemeshOptions o;
    o.target_edge_length = 1.08 * std::sqrt(4.0 * m->area() / (std::sqrt(3.0) * 20000.0));
    o.fill_holes = true;
    remeshed = std::make_unique<Mesh>(isotropic_remesh(*m, o));
  }
  return remeshed.get();
#else
  return nullptr;
#endif
}

void BM_ShapeSignature(benchmark::State& state) {
  const Mesh* m = shape(static_cast<int>(state.range(0)));
  if (!m) {
    state.SkipWithError("shared data or CGAL missing");
    return;
  }
  ShapeSignatureOptions o;
  o.field.constraints = static_cast<FieldConstraints>(state.range(1));
  ShapeSignature s;
  for (auto _ : state) benchmark::DoNotOptimize(s = shape_signature(*m, o));
  state.counters["faces"] = m->num_faces();
  state.counters["geometry_s"] = s.seconds_geometry;
  state.counters["field_s"] = s.seconds_field;
  state.counters["conformal_s"] = s.seconds_conformal;
  state.counters["histograms_s"] = s.seconds_histograms;
  state.SetLabel(std::string(m == shape(0) ? "crane" : "horse remeshed") + ", " +
                 to_string(o.field.constraints));
}

// Args: shape (0 crane as shipped, 1 horse remeshed), constraints (FieldConstraints: 0 pipeline, 1 centre,
// 2 diameter).
BENCHMARK(BM_ShapeSignature)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace hskel
