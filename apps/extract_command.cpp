// hskel extract POSES... -o DIR: the skeleton from several poses of one character (SPEC stages 1-7). Its flags
// are the extraction's (extract_flags.h).
#include <memory>

#include "cli_support.h"
#include "extract_flags.h"

namespace hskel::cli {

Command add_extract_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("extract", "Skeleton from several poses of one character (SPEC stages 1-7)");
  auto a = std::make_shared<ExtractArgs>();
  add_extract_flags(cmd, "extract", ctx.args, *a);
  return {cmd, [&ctx, a] {
            finish_extract_options(*a);
            const ReadPoses p = read_poses(*a, ctx.reporter);
            run_extract(a->in, p.meshes, p.source, a->options, a->out, p.seconds, ctx.reporter);
          }};
}

}  // namespace hskel::cli
