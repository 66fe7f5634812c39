// hskel retrieve-benchmark: the shape-retrieval protocol on the shared data (paper §4.4): the labelled
// collection of retrieval_set.h, every shape remeshed on its own by CGAL, then `hskel retrieve` on it. Built
// only with CGAL.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.h"
#include "hskel/eval/retrieval_set.h"
#include "hskel/io/write_mesh.h"
#include "hskel/remesh/isotropic_remesh.h"

namespace hskel::cli {
namespace {

struct RetrieveBenchmarkArgs {
  std::string data = "../shared/data", out = "retrieval-out", keep;
  bool gallop_class = false;
  RetrievalSetOptions set;
  RetrievalOptions options;
};

void run_retrieve_benchmark(RetrieveBenchmarkArgs& a, const Reporter& reporter) {
  const auto t0 = std::chrono::steady_clock::now();
  a.set.gallop_is_horse = !a.gallop_class;
  const auto given = load_retrieval_set(a.data, a.set, reporter);
  const auto t1 = std::chrono::steady_clock::now();
  const auto shapes = remesh_retrieval_set(
      given,
      [](const Mesh& m, double edge, bool fill_holes) {
        IsotropicRemeshOptions o;
        o.target_edge_length = edge;
        o.fill_holes = fill_holes;
        return isotropic_remesh(m, o);
      },
      a.set, reporter);
  const double remesh_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  if (!a.keep.empty()) {
    std::filesystem::create_directories(a.keep);
    for (const auto& s : shapes)
      write_mesh((std::filesystem::path(a.keep) / (s.name + ".obj")).string(), s.mesh);
    write_text((std::filesystem::path(a.keep) / "labels.txt").string(), retrieval_labels(shapes));
    reporter.info(std::to_string(shapes.size()) + " remeshed shapes and labels.txt -> " + a.keep);
  }
  std::vector<Mesh> meshes;
  std::vector<std::string> names, classes;
  for (const auto& s : shapes) {
    meshes.push_back(s.mesh);
    names.push_back(s.name);
    classes.push_back(s.label);
  }
  const RetrievalReport r = retrieve(meshes, names, classes, a.options, reporter);
  write_retrieval(a.out, r, a.options, reporter);
  std::printf("%s\n", retrieval_markdown(r).c_str());
  std::printf("retrieval benchmark of %zu shapes (remeshing %.1f s) in %.1f s -> %s\n", shapes.size(),
              remesh_seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              a.out.c_str());
}

}  // namespace

Command add_retrieve_benchmark_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand(
      "retrieve-benchmark",
      "The shape-retrieval benchmark: every pose of the shared characters remeshed on its own, one class per "
      "character, then retrieve; DIR/retrieval.md, retrieval.json, precision_recall.png");
  auto a = std::make_shared<RetrieveBenchmarkArgs>();
  cmd->add_option("--data", a->data, "The shared data folder")->capture_default_str();
  cmd->add_option("-o,--output", a->out, "Output directory")->capture_default_str();
  cmd->add_option("--faces", a->set.faces, "Target triangles per remeshed shape")->capture_default_str();
  cmd->add_option("--seed", a->set.seed, "Seed of the per-shape edge-length jitter")->capture_default_str();
  cmd->add_option("--edge-jitter", a->set.edge_jitter, "Relative spread of the per-shape edge lengths")
      ->capture_default_str();
  cmd->add_flag("--gallop-class", a->gallop_class, "The horse's gallop frames as a class of their own");
  cmd->add_flag(
      "--keep-holes", [a](std::int64_t) { a->set.watertight = false; },
      "Remesh the shapes with their holes (default: holes closed first, the watertight setting)");
  cmd->add_flag("--primitives", a->set.primitives, "Add the bent cylinder and cube classes");
  cmd->add_option("--keep-remeshed", a->keep,
                  "Also write the remeshed shapes and labels.txt to this directory");
  add_retrieval_flags(cmd, a->options);
  return {cmd, [&ctx, a] { run_retrieve_benchmark(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
