// hskel rig POSES... -o DIR: the skeleton (as `extract`, whose flags apply) and the rig built on it (build_rig.h):
// per-pose bone transforms, pose parameters, bone-heat and fitted weights, correspondences, each pose reconstructed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.h"
#include "export_flags.h"
#include "extract_flags.h"
#include "hskel/core/error.h"
#include "hskel/io/write_rig.h"
#include "hskel/io/write_skeleton.h"
#include "hskel/rig/build_rig.h"
#include "hskel/rig/linear_blend_skinning.h"

namespace hskel::cli {
namespace {

struct RigArgs {
  ExtractArgs extract;
  RigOptions rig;
  bool no_visibility = false;
  ExportArgs exports;
};

void run_rig(RigArgs& a, const Reporter& reporter) {
  finish_extract_options(a.extract);
  if (a.no_visibility) a.rig.heat.visibility = false;
  a.rig.threads = a.extract.options.threads;
  std::string why;
  if (!a.rig.is_valid(&why)) throw InvalidInput("rig options: " + why);
  check_export_args(a.exports);
  const ReadPoses p = read_poses(a.extract, reporter);
  std::vector<const Mesh*> poses;
  for (const Mesh& m : p.meshes) poses.push_back(&m);
  ExtractOptions eo = a.extract.options;
  eo.keep_geometry = true;
  const auto t0 = std::chrono::steady_clock::now();
  const ExtractResult x = extract_skeleton(poses, p.source, eo, reporter);
  const auto t1 = std::chrono::steady_clock::now();
  const Rig rig = build_rig(poses, x, a.rig, reporter);
  const double rig_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const std::string& out = a.extract.out;
  std::filesystem::create_directories(out);
  write_skeleton_json((std::filesystem::path(out) / "skeleton.json").string(), x, a.extract.in, eo,
                      {{"read", p.seconds}, {"rig", rig_seconds}});
  write_skeleton_inspection(out, x);
  write_rig(out, rig, poses, a.extract.in);
  std::printf("rig of %zu poses -> %s/rig.json\n", poses.size(), out.c_str());
  std::printf("  %d joints, %zu bones, root %s; seconds: extract %.3f, rig %.3f\n", rig.skeleton.num_joints(),
              rig.bone_joint.size(), rig.skeleton.names[rig.root].c_str(),
              std::chrono::duration<double>(t1 - t0).count(), rig_seconds);
  const Mesh& ref = *poses[rig.reference];
  for (size_t k = 0; k < poses.size(); ++k) {
    const double d = poses[k]->bbox_diagonal();
    const auto fitted = reconstruction_error(linear_blend_skinning(ref.V(), rig.weights, rig.transforms[k]),
                                             rig.correspondence[k].position, d);
    const auto heat = reconstruction_error(linear_blend_skinning(ref.V(), rig.heat_weights, rig.transforms[k]),
                                           rig.correspondence[k].position, d);
    std::printf("  pose %2zu: LBS error / diagonal, fitted weights RMSE %.4f (max %.4f), bone heat %.4f (max %.4f)%s\n", k,
                fitted.rmse, fitted.max, heat.rmse, heat.max,
                rig.identical_connectivity[k] ? "" : "; correspondence by intrinsic match and closest points");
  }
  run_exports(a.exports, rig, ref);
}

}  // namespace

Command add_rig_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand(
      "rig", "Skeleton and rig: per-pose bone transforms, skinning weights fitted to the poses, reconstructions");
  auto a = std::make_shared<RigArgs>();
  add_extract_flags(cmd, "rig", ctx.args, a->extract);
  RigOptions& r = a->rig;
  cmd->add_option("--root", r.root, "Root joint by name (default: the central junction)")->group("Rig");
  cmd->add_option("--weight-prior", r.fit.lambda,
                  "Pull of the fitted weights towards the bone-heat weights; 0: the examples alone")
      ->capture_default_str()
      ->group("Rig");
  cmd->add_option("--alternations", r.alternations, "Twist and weight fits after the first")
      ->capture_default_str()
      ->group("Rig");
  cmd->add_option("--closest-point-rounds", r.closest_point_rounds,
                  "Correspondence refinements by closest points after skinning (poses of their own triangulation)")
      ->capture_default_str()
      ->group("Rig");
  cmd->add_flag("--no-visibility", a->no_visibility,
                "Bone heat attaches every vertex to its nearest bone, seen or not")
      ->group("Rig");
  add_export_flags(cmd, a->exports, "Exports");
  return {cmd, [&ctx, a] { run_rig(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
