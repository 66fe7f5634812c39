// hskel benchmark: the one-run benchmark protocol (run_benchmark.h) on the shared data sets, with CGAL's
// remeshing and mean-curvature-flow skeleton as its hooks when the optional target is built.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.h"
#include "hskel/eval/run_benchmark.h"
#include "hskel/eval/shared_datasets.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/peer/mcf_skeleton.h"
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel::cli {
namespace {

struct BenchmarkArgs {
  std::string data = "../shared/data", out = "benchmark-out";
  std::vector<std::string> sets;
  BenchmarkOptions options;
  bool no_paper = false, no_rig = false, no_leave_one_out = false;
};

BenchmarkHooks cgal_hooks() {
  BenchmarkHooks hooks;
#ifdef HSKEL_HAVE_CGAL
  hooks.remesh = [](const Mesh& m, double edge) {
    IsotropicRemeshOptions o;
    o.target_edge_length = edge;
    return isotropic_remesh(m, o);
  };
  hooks.peer = [](const Mesh& m) { return mcf_skeleton(m); };
  hooks.peer_name = "CGAL MCF";
#else
  spdlog::warn("built without CGAL: no remeshed runs, no invariance and no peer (rebuild with CGAL)");
#endif
  return hooks;
}

void run_benchmark_command(BenchmarkArgs& a, const Reporter& reporter) {
  if (a.sets.empty()) {
    a.sets = shared_dataset_names();
    a.sets.push_back("synthetic");
  }
  if (a.no_paper) a.options.paper_row = false;
  if (a.no_rig) a.options.rig = false;
  if (a.no_leave_one_out) a.options.rig_leave_one_out = false;
  const auto t0 = std::chrono::steady_clock::now();
  const auto sets = load_shared_datasets(a.data, a.sets, reporter);
  const auto rows = run_benchmark(sets, cgal_hooks(), a.options, reporter);
  const std::string md = benchmark_markdown(rows);
  std::filesystem::create_directories(a.out);
  const auto md_path = std::filesystem::path(a.out) / "benchmark.md";
  const auto json_path = std::filesystem::path(a.out) / "benchmark.json";
  write_text(md_path.string(), md);
  write_text(json_path.string(), benchmark_json(rows, a.options));
  std::printf("%s\n", md.c_str());
  std::printf("benchmark of %zu data sets in %.1f s -> %s, %s\n", rows.size(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              md_path.string().c_str(), json_path.string().c_str());
}

}  // namespace

Command add_benchmark_command(CLI::App& app, Context& ctx) {
  auto* cmd =
      app.add_subcommand("benchmark",
                         "The one-run benchmark: remesh every pose of every shared set, extract, score "
                         "against ground truth and the peer; one markdown table and one JSON file");
  auto a = std::make_shared<BenchmarkArgs>();
  BenchmarkOptions& o = a->options;
  cmd->add_option("--data", a->data, "The shared data folder")->capture_default_str();
  cmd->add_option("--sets", a->sets, "Data sets to run (default: every shared set, then 'synthetic')")
      ->delimiter(',');
  cmd->add_option("-o,--output", a->out, "Output directory (benchmark.md, benchmark.json)")
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "Seed of the per-pose remeshing edge lengths")->capture_default_str();
  cmd->add_option("--edge-jitter", o.edge_jitter, "Relative spread of the per-pose edge lengths")
      ->capture_default_str();
  cmd->add_option("--tolerance", o.tolerance, "Matching tolerance / bbox diagonal")->capture_default_str();
  cmd->add_flag("--no-rig", a->no_rig, "Skip the rig on the remeshed poses (its table and JSON)");
  cmd->add_flag("--no-leave-one-out", a->no_leave_one_out, "Skip the rig's leave-one-out fits");
  cmd->add_flag("--no-paper", a->no_paper,
                "Skip the paper's method on the remeshed poses (the hskel-paper rows)");
  cmd->add_option("--keep-remeshed", o.remeshed_dir,
                  "Also write every remeshed pose, and each set's two skeletons (<set>_given.json, "
                  "<set>_remeshed.json), to this directory");
  return {cmd, [&ctx, a] { run_benchmark_command(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
