#include "export_flags.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "hskel/core/error.h"
#include "hskel/io/write_bvh.h"
#include "hskel/io/write_gltf_rig.h"
#include "hskel/io/write_rignet_rig.h"

namespace hskel::cli {

void add_export_flags(CLI::App* cmd, ExportArgs& a, const std::string& group) {
  cmd->add_option("--glb", a.glb, "Write the rigged, animated mesh as glTF binary (keyframe k = pose k)")
      ->group(group);
  cmd->add_option("--bvh", a.bvh, "Write the skeleton and its poses as BVH (one frame per pose)")
      ->group(group);
  cmd->add_option("--rignet", a.rignet, "Write RigNet's plain-text rig (joints, root, hier, skin lines)")
      ->group(group);
  cmd->add_option("--fps", a.fps, "Frames per second of the GLB's keyframes and the BVH's frames")
      ->capture_default_str()
      ->group(group);
  cmd->add_flag("--heat", a.heat, "Export the bone-heat weights instead of the fitted ones")->group(group);
}

void check_export_args(const ExportArgs& a) {
  GltfRigOptions g;
  g.frames_per_second = a.fps;
  std::string why;
  if (!g.is_valid(&why)) throw InvalidInput("--fps: " + why);
  for (const std::string* f : {&a.glb, &a.bvh, &a.rignet}) {
    if (f->empty()) continue;
    const std::filesystem::path dir = std::filesystem::path(*f).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir))
      throw InvalidInput(*f + ": the directory " + dir.string() + " does not exist");
  }
}

void run_exports(const ExportArgs& a, const Rig& rig, const Mesh& reference) {
  if (!a.glb.empty()) {
    GltfRigOptions g;
    g.frames_per_second = a.fps;
    g.heat_weights = a.heat;
    write_gltf_rig(a.glb, rig, reference, g);
    std::printf("  GLB: %d joints, %d vertices, %d keyframes -> %s\n", rig.skeleton.num_joints(),
                reference.num_vertices(), rig.skeleton.num_poses(), a.glb.c_str());
  }
  if (!a.bvh.empty()) {
    BvhOptions b;
    b.frames_per_second = a.fps;
    write_bvh(a.bvh, rig, b);
    const auto dev = bvh_joint_deviation(rig, bvh_motion(rig, b), reference.bbox_diagonal());
    std::printf(
        "  BVH: %d joints, %zu frames -> %s; joints off the rig's by at most %.2e of the diagonal (pose "
        "%td)\n",
        rig.skeleton.num_joints(), dev.size(), a.bvh.c_str(), *std::max_element(dev.begin(), dev.end()),
        std::max_element(dev.begin(), dev.end()) - dev.begin());
  }
  if (!a.rignet.empty()) {
    RigNetOptions r;
    r.heat_weights = a.heat;
    write_rignet_rig(a.rignet, rig, r);
    std::printf("  RigNet rig: %d joints -> %s\n", rig.skeleton.num_joints(), a.rignet.c_str());
  }
}

}  // namespace hskel::cli
