// hskel mcf-skeleton MESH -o DIR: the CGAL mean-curvature-flow skeleton of one mesh (the static-mesh peer of
// the benchmark), as a skeleton.json that `hskel eval` scores. Built only with CGAL.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.h"
#include "hskel/io/read_mesh.h"
#include "hskel/io/write_skeleton.h"
#include "hskel/peer/mcf_skeleton.h"

namespace hskel::cli {
namespace {

struct McfArgs {
  std::string in, out;
};

void run_mcf_skeleton(const McfArgs& a, const Reporter& reporter) {
  const Mesh mesh = read_mesh(a.in, {}, reporter);
  const auto t0 = std::chrono::steady_clock::now();
  const Skeleton sk = mcf_skeleton(mesh);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::filesystem::create_directories(a.out);
  const std::string path = (std::filesystem::path(a.out) / "skeleton.json").string();
  write_graph_skeleton_json(path, a.in, sk.joints, sk.bones, "cgal-mcf", sec);
  std::printf("%s: CGAL mean-curvature-flow skeleton, %ld nodes, %zu edges in %.3f s -> %s\n", a.in.c_str(),
              static_cast<long>(sk.joints.rows()), sk.bones.size(), sec, path.c_str());
}

}  // namespace

Command add_mcf_skeleton_command(CLI::App& app, Context& ctx) {
  auto* cmd =
      app.add_subcommand("mcf-skeleton",
                         "The CGAL mean-curvature-flow skeleton of one mesh (the static-mesh peer), as a "
                         "skeleton.json that `eval` scores");
  auto a = std::make_shared<McfArgs>();
  cmd->add_option("MESH", a->in, "Input mesh (closed)")->required();
  cmd->add_option("-o,--output", a->out, "Output directory")->required();
  return {cmd, [&ctx, a] { run_mcf_skeleton(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
