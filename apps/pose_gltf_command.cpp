// hskel pose-gltf FILE --animation NAME -o DIR: pose a skinned, animated glTF by linear blend skinning.
#include <cstdio>
#include <memory>

#include "cli_support.h"
#include "hskel/io/gltf_animation.h"

namespace hskel::cli {
namespace {

struct PoseGltfArgs {
  std::string in, animation, out;
  int frames = 8;
  bool at_keys = false;
};

void run_pose_gltf(const PoseGltfArgs& a, const Reporter& reporter) {
  const GltfSkinnedMesh skinned = read_gltf_skin(a.in);
  const auto frames =
      a.at_keys ? pose_gltf_keys(skinned, a.animation) : pose_gltf_animation(skinned, a.animation, a.frames);
  const auto files = write_posed_frames(a.out, skinned, a.animation, frames, reporter);
  std::printf("%s: %zu joints, %zu corners, %ld triangles; animation '%s' -> %zu poses in %s\n", a.in.c_str(),
              skinned.joint_names.size(), static_cast<size_t>(skinned.rest_vertices.rows()),
              static_cast<long>(skinned.faces.rows()), a.animation.c_str(), files.size(), a.out.c_str());
  for (size_t k = 0; k < frames.size(); ++k)
    std::printf("  %s  t = %.4f s\n", files[k].c_str(), frames[k].time);
  std::printf("  ground truth -> %s/skeleton_truth.json\n", a.out.c_str());
}

}  // namespace

Command add_pose_gltf_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("pose-gltf", "Pose a skinned, animated glTF/GLB by linear blend skinning");
  auto a = std::make_shared<PoseGltfArgs>();
  cmd->add_option("FILE", a->in, "Skinned glTF file (.gltf or .glb)")->required();
  cmd->add_option("--animation", a->animation, "Name of the animation to sample")->required();
  cmd->add_option("--frames", a->frames, "Evenly spaced frames over the animation")->capture_default_str();
  cmd->add_flag("--at-keys", a->at_keys, "One frame at every key time instead (e.g. a GLB of `hskel export`)");
  cmd->add_option("-o,--output", a->out, "Output directory (pose_NN.obj, skeleton_truth.json)")->required();
  return {cmd, [&ctx, a] { run_pose_gltf(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
