// hskel export RIG_DIR --glb out.glb [--bvh out.bvh] [--rignet rig.txt] [--root NAME]: a rig written by
// `hskel rig` (read_rig.h) exported for other tools (write_gltf_rig.h, write_bvh.h, write_rignet_rig.h),
// re-rooted first when
// --root names a joint (reroot_rig in rig_export.h).
#include <cstdio>
#include <memory>

#include "cli_support.h"
#include "export_flags.h"
#include "hskel/core/error.h"
#include "hskel/io/read_rig.h"
#include "hskel/io/rig_export.h"
#include "hskel/rig/reroot_skeleton.h"

namespace hskel::cli {
namespace {

struct ExportCommandArgs {
  std::string dir, root;
  ExportArgs exports;
};

void run_export(const ExportCommandArgs& a) {
  if (!a.exports.any()) throw InvalidInput("export: nothing to write; give --glb, --bvh or --rignet");
  check_export_args(a.exports);
  const RigFile file = read_rig(a.dir);
  Rig rig = file.rig;
  check_exportable_rig(rig, &file.reference);
  if (!a.root.empty()) rig = reroot_rig(rig, rig_root(rig.skeleton, rig.reference, a.root));
  std::printf("rig %s: %d joints, %zu bones, %d poses, root %s\n", a.dir.c_str(), rig.skeleton.num_joints(),
              rig.bone_joint.size(), rig.skeleton.num_poses(), rig.skeleton.names[rig.root].c_str());
  run_exports(a.exports, rig, file.reference);
}

}  // namespace

Command add_export_command(CLI::App& app, Context& ctx) {
  auto* cmd =
      app.add_subcommand("export", "Export a rig directory (from `hskel rig`) as GLB, BVH or RigNet's rig");
  auto a = std::make_shared<ExportCommandArgs>();
  cmd->add_option("RIG_DIR", a->dir, "Directory written by `hskel rig` (rig.json, reference.obj, weights)")
      ->required();
  add_export_flags(cmd, a->exports, "Exports");
  cmd->add_option("--root", a->root, "Root joint by name (default: the rig's root, its central junction)");
  return {cmd, [a] { run_export(*a); }};
}

}  // namespace hskel::cli
