// End-to-end skeleton extraction on the Sumner horse (issue 3 "Speed"): the 12 gallop frames as shipped
// (identical connectivity: the fast path), and 16 horse poses each isotropically remeshed (CGAL) to its own
// triangulation of ~20k triangles, the paper's Table 1 setting (230 s in 2009). Stage times are reported as
// counters (seconds), with the process's peak resident memory.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "bench_support.h"
#include "hskel/core/peak_memory.h"
#include "hskel/skeleton/extract_skeleton.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel {
namespace {

std::vector<std::string> horse_files(int count) {
  std::vector<std::string> out{"sumner-deftransfer/horse-poses/horse-poses.obj"};
  for (int i = 1; i <= 10 && static_cast<int>(out.size()) < count; ++i)
    out.push_back("sumner-deftransfer/horse-poses/" + std::to_string(i) + ".obj");
  for (const char* g : {"0001", "0004", "0007", "0013", "0016", "0019", "0025", "0028", "0031", "0037", "0040", "0043"})
    if (static_cast<int>(out.size()) < count) out.push_back(std::string("sumner-deftransfer/horse-gallop/") + g + ".obj");
  return out;
}

void report(benchmark::State& state, const ExtractResult& r, int faces) {
  state.counters["poses"] = static_cast<double>(r.positions.size());
  state.counters["faces_per_pose"] = faces;
  state.counters["joints"] = static_cast<double>(r.joints.size());
  state.counters["s_map_source"] = r.timings.map_source;
  state.counters["s_harmonic"] = r.timings.harmonic;
  state.counters["s_reeb"] = r.timings.reeb;
  state.counters["s_joints"] = r.timings.joints;
  state.counters["s_optimise"] = r.timings.optimise;
  state.counters["s_total"] = r.timings.total;
  state.counters["length_spread"] = r.bone_length_spread;
  state.counters["peak_MB"] = peak_memory_mb();
}

void BM_ExtractHorseGallop(benchmark::State& state) {
  std::vector<const Mesh*> poses;
  for (const char* g : {"0001", "0004", "0007", "0013", "0016", "0019", "0025", "0028", "0031", "0037", "0040", "0043"}) {
    const Mesh* m = bench::shared_mesh(std::string("sumner-deftransfer/horse-gallop/") + g + ".obj");
    if (!m) {
      state.SkipWithError("../shared/data missing");
      return;
    }
    poses.push_back(m);
  }
  ExtractResult r;
  for (auto _ : state) r = extract_skeleton(poses, 5229);  // the nose (y up, +z forward)
  report(state, r, poses[0]->num_faces());
}
BENCHMARK(BM_ExtractHorseGallop)->Unit(benchmark::kSecond)->Iterations(1);

#ifdef HSKEL_HAVE_CGAL
void BM_ExtractHorse16Remeshed20k(benchmark::State& state) {
  static std::vector<Mesh> remeshed;
  if (remeshed.empty()) {
    const auto files = horse_files(16);
    for (size_t i = 0; i < files.size(); ++i) {
      const Mesh* m = bench::shared_mesh(files[i]);
      if (!m) {
        state.SkipWithError("../shared/data missing");
        return;
      }
      IsotropicRemeshOptions o;
      // ~20k triangles, with an edge length that differs from pose to pose (+-8%) so that no two poses
      // share a triangulation.
      const double base = std::sqrt(4.0 * m->area() / (std::sqrt(3.0) * 20000.0));
      o.target_edge_length = base * (1.0 + 0.08 * std::sin(1.7 * static_cast<double>(i)));
      remeshed.push_back(isotropic_remesh(*m, o));
    }
  }
  std::vector<const Mesh*> poses;
  for (const auto& m : remeshed) poses.push_back(&m);
  // The nose of the remeshed reference: its vertex of largest z.
  int nose = 0;
  remeshed[0].V().col(2).maxCoeff(&nose);
  ExtractResult r;
  for (auto _ : state) r = extract_skeleton(poses, nose);
  report(state, r, remeshed[0].num_faces());
}
BENCHMARK(BM_ExtractHorse16Remeshed20k)->Unit(benchmark::kSecond)->Iterations(1);
#endif

}  // namespace
}  // namespace hskel
