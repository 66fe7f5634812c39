// hskel synth -o DIR: a synthetic articulated figure with known joints, each pose meshed on its own.
#include <cstdio>
#include <memory>

#include "cli_support.h"
#include "hskel/synth/synthetic_figure.h"

namespace hskel::cli {
namespace {

struct SynthArgs {
  std::string out;
  SyntheticFigureOptions options;
};

void run_synth(const SynthArgs& a, const Reporter& reporter) {
  const auto fig = synthetic_figure(a.options, reporter);
  write_synthetic_figure(a.out, fig);
  std::printf("synthetic figure: %zu joints, %zu poses -> %s\n", fig.joint_names.size(), fig.poses.size(),
              a.out.c_str());
  for (size_t k = 0; k < fig.poses.size(); ++k)
    std::printf("  pose %zu: %d vertices, %d faces, source vertex %d\n", k, fig.poses[k].mesh.num_vertices(),
                fig.poses[k].mesh.num_faces(), fig.poses[k].source_vertex);
}

}  // namespace

Command add_synth_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("synth", "Generate a synthetic articulated figure in several poses");
  auto a = std::make_shared<SynthArgs>();
  SyntheticFigureOptions& o = a->options;
  cmd->add_option("-o,--output", a->out, "Output directory")->required();
  cmd->add_option("--poses", o.num_poses, "Number of poses")->capture_default_str();
  cmd->add_option("--limbs", o.num_limbs, "Number of limbs (2-4)")->capture_default_str();
  cmd->add_option("--bones-per-limb", o.bones_per_limb, "Bones per limb (2-3)")->capture_default_str();
  cmd->add_option("--cell-size", o.cell_size, "Meshing cell size (figure height ~1)")->capture_default_str();
  cmd->add_option("--max-bend", o.max_bend_degrees, "Largest joint rotation, degrees")->capture_default_str();
  cmd->add_option("--seed", o.seed, "Random seed")->capture_default_str();
  return {cmd, [&ctx, a] { run_synth(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
