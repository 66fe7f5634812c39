// The export flags shared by `hskel export` and `hskel rig` (--glb, --bvh, --rignet, --fps, --heat), and the
// run that writes the files they name from a rig.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "hskel/mesh/mesh.h"
#include "hskel/rig/rig.h"

namespace hskel::cli {

struct ExportArgs {
  std::string glb, bvh, rignet;
  double fps = 24.0;
  bool heat = false;

  bool any() const { return !glb.empty() || !bvh.empty() || !rignet.empty(); }
};

// Adds the flags to `cmd` under `group`; `a` must outlive the parse.
void add_export_flags(CLI::App* cmd, ExportArgs& a, const std::string& group);

// Checks the flags before any work (the options, and that every named file's directory exists). Throws
// InvalidInput.
void check_export_args(const ExportArgs& a);

// Writes every file the flags name and prints one line each (the BVH's: its joints' largest distance from the
// rig's over the reference's diagonal). reference: the mesh the rig's weights belong to.
void run_exports(const ExportArgs& a, const Rig& rig, const Mesh& reference);

}  // namespace hskel::cli
