// The extraction's flags, shared by the commands that extract a skeleton (extract, rig, segment): the poses, the
// output, the source, and one flag per ExtractOptions field a user may want to change, the tuning ones under
// "Advanced", in the order of the stages (extract_options.h).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli_support.h"
#include "hskel/mesh/mesh.h"
#include "hskel/skeleton/extract_options.h"

namespace hskel::cli {

struct ExtractArgs {
  std::vector<std::string> in;
  std::string out;
  SourceArgs source;
  ExtractOptions options;
  bool paper = false;
  bool scanned_paper = false;  // --paper seen on the command line before the parse (wants_paper)
  // Flags that switch an option off, and the option CLI11 takes by name; applied by finish_extract_options.
  bool no_refine = false, no_limb_sections = false, distance_groups = false, no_source_side = false,
       no_source_retry = false, no_branch_roots = false;
  std::string curvature_change;
};

// Adds the extraction's flags to `cmd` (a subcommand named `command`). With --paper among `args` after the command,
// the options start from ExtractOptions::paper() before the flags bind their defaults, so that the other flags
// override it. `a` must outlive the parse.
void add_extract_flags(CLI::App* cmd, const std::string& command, const std::vector<std::string>& args,
                       ExtractArgs& a);

// After the parse: applies the off switches, and checks what can be checked without the meshes (the options,
// --reference, --source). Throws InvalidInput.
void finish_extract_options(ExtractArgs& a);

// The poses read, and the reference's source (-1: chosen automatically).
struct ReadPoses {
  std::vector<Mesh> meshes;
  double seconds = 0.0;
  int source = -1;
};
ReadPoses read_poses(const ExtractArgs& a, const Reporter& reporter);

}  // namespace hskel::cli
