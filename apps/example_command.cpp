// hskel example [-o DIR]: the bundled example, generated (the synthetic figure) and run through the pipeline.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.h"
#include "hskel/synth/synthetic_figure.h"

namespace hskel::cli {
namespace {

void run_example(const std::string& out, const Reporter& reporter) {
  const auto fig = synthetic_figure({}, reporter);
  write_synthetic_figure(out, fig);
  std::printf("example: synthetic figure with %zu joints in %zu independently meshed poses -> %s\n",
              fig.joint_names.size(), fig.poses.size(), out.c_str());
  std::vector<std::string> files;
  std::vector<Mesh> meshes;
  for (size_t k = 0; k < fig.poses.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "pose_%02zu.obj", k);
    files.push_back((std::filesystem::path(out) / name).string());
    meshes.push_back(fig.poses[k].mesh);
  }
  const auto& pose0 = fig.poses[0];
  const auto r = harmonic_field(pose0.mesh, pose0.source_vertex, {}, reporter);
  write_harmonic((std::filesystem::path(out) / "pose_00.harmonic.ply").string(), pose0.mesh, r);
  run_extract(files, meshes, pose0.source_vertex, {}, (std::filesystem::path(out) / "skeleton").string(), 0.0,
              reporter);
}

}  // namespace

Command add_example_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("example", "Generate the bundled example and run the pipeline on it");
  auto out = std::make_shared<std::string>("example");
  cmd->add_option("-o,--output", *out, "Output directory")->capture_default_str();
  return {cmd, [&ctx, out] { run_example(*out, ctx.reporter); }};
}

}  // namespace hskel::cli
