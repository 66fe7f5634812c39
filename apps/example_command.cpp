// hskel example [-o DIR]: the bundled example, generated (the synthetic figure) and run through the pipeline:
// the skeleton (DIR/skeleton), the rig on it (DIR/rig, build_rig.h) and its exports for other tools:
// DIR/rig.glb (open it in Blender), DIR/rig.bvh and DIR/rig_rignet.txt.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.h"
#include "export_flags.h"
#include "hskel/io/write_rig.h"
#include "hskel/rig/build_rig.h"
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
  const std::filesystem::path dir(out);
  write_harmonic((dir / "pose_00.harmonic.ply").string(), pose0.mesh, r);
  ExtractOptions eo;
  eo.keep_geometry = true;  // the rig reuses the extraction's operators
  const ExtractResult x =
      run_extract(files, meshes, pose0.source_vertex, eo, (dir / "skeleton").string(), 0.0, reporter);
  std::vector<const Mesh*> poses;
  for (const Mesh& m : meshes) poses.push_back(&m);
  const Rig rig = build_rig(poses, x, {}, reporter);
  write_rig((dir / "rig").string(), rig, poses, files);
  std::printf("rig: %d joints, %zu bones, root %s -> %s/rig/rig.json\n", rig.skeleton.num_joints(),
              rig.bone_joint.size(), rig.skeleton.names[rig.root].c_str(), out.c_str());
  ExportArgs e;
  e.glb = (dir / "rig.glb").string();
  e.bvh = (dir / "rig.bvh").string();
  e.rignet = (dir / "rig_rignet.txt").string();
  run_exports(e, rig, *poses[rig.reference]);
}

}  // namespace

Command add_example_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("example", "Generate the bundled example and run the pipeline on it");
  auto out = std::make_shared<std::string>("example");
  cmd->add_option("-o,--output", *out, "Output directory")->capture_default_str();
  return {cmd, [&ctx, out] { run_example(*out, ctx.reporter); }};
}

}  // namespace hskel::cli
