// hskel command-line tool: the dispatcher. Each subcommand registers itself from its own file
// (*_command.cpp, declared in cli_support.h); here the app is built, the command line parsed, logging set up,
// the parsed subcommand run, and its errors turned into one line on stderr and a non-zero exit status
// (hskel::Error: 1, any other exception: 2; a command-line error: CLI11's message and status).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <vector>

#include "cli_support.h"
#include "hskel/core/error.h"

int main(int argc, char** argv) {
  namespace cli = hskel::cli;
  CLI::App app{"hskel: animation skeletons from example poses (He, Xiao, Seah 2009, harmonic 1-forms)"};
  app.require_subcommand(1);
  cli::Context ctx;
  ctx.args.assign(argv + 1, argv + argc);
  app.add_flag("-v,--verbose", ctx.verbose, "Print debug lines and progress");
  const std::vector<cli::Command> commands{
      cli::add_info_command(app, ctx),      cli::add_harmonic_command(app, ctx),
      cli::add_extract_command(app, ctx),   cli::add_rig_command(app, ctx),
      cli::add_segment_command(app, ctx),   cli::add_export_command(app, ctx),
      cli::add_eval_command(app, ctx),
      cli::add_synth_command(app, ctx),     cli::add_example_command(app, ctx),
      cli::add_pose_gltf_command(app, ctx), cli::add_benchmark_command(app, ctx),
      cli::add_signature_command(app, ctx), cli::add_retrieve_command(app, ctx),
#ifdef HSKEL_HAVE_CGAL
      cli::add_remesh_command(app, ctx),    cli::add_mcf_skeleton_command(app, ctx),
      cli::add_retrieve_benchmark_command(app, ctx),
#endif
  };
  // Set after the subcommands exist, so that they do not inherit it.
  app.footer(
      "Run `hskel COMMAND --help` for a command's flags: the everyday ones first, the tuning ones (extract, "
      "harmonic) under \"Advanced\".");

  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_mt("hskel"));
  spdlog::set_pattern("%^[%l]%$ %v");
  spdlog::set_level(ctx.verbose ? spdlog::level::debug : spdlog::level::info);
  ctx.reporter = cli::make_reporter(ctx.verbose);

  try {
    for (const cli::Command& c : commands)
      if (c.app->parsed()) c.run();
  } catch (const hskel::Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("unexpected error: {}", e.what());
    return 2;
  }
  return 0;
}
