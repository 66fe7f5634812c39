// hskel segment POSES... -o DIR: the skeleton-driven segmentation (paper §4.3): the rig's weights label the reference
// by its strongest bone (--merge-chains: by its chain of bones), and every pose takes the labels through the
// correspondence. Writes DIR/segment_KK.ply (each pose with per-vertex `label` and colours) and DIR/segments.json.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "extract_flags.h"
#include "hskel/io/write_mesh.h"
#include "hskel/rig/build_rig.h"
#include "hskel/rig/segment_by_bones.h"

namespace hskel::cli {
namespace {

struct SegmentArgs {
  ExtractArgs extract;
  bool merge_chains = false, heat = false;
};

void run_segment(SegmentArgs& a, const Reporter& reporter) {
  finish_extract_options(a.extract);
  const ReadPoses p = read_poses(a.extract, reporter);
  std::vector<const Mesh*> poses;
  for (const Mesh& m : p.meshes) poses.push_back(&m);
  ExtractOptions eo = a.extract.options;
  eo.keep_geometry = true;
  const ExtractResult x = extract_skeleton(poses, p.source, eo, reporter);
  RigOptions ro;
  ro.threads = eo.threads;
  const Rig rig = build_rig(poses, x, ro, reporter);
  const Segmentation s = segment_by_bones(rig, a.merge_chains, a.heat);
  const std::filesystem::path dir(a.extract.out);
  std::filesystem::create_directories(dir);
  nlohmann::json parts = nlohmann::json::array();
  for (size_t l = 0; l < s.names.size(); ++l) parts.push_back({{"label", l}, {"name", s.names[l]}, {"bones", s.bones[l]}});
  nlohmann::json files = nlohmann::json::array();
  for (size_t k = 0; k < poses.size(); ++k) {
    const Eigen::VectorXi labels = static_cast<int>(k) == rig.reference
                                       ? s.label
                                       : carry_labels(s.label, rig.correspondence[k], *poses[k]);
    char name[48];
    std::snprintf(name, sizeof name, "segment_%02zu.ply", k);
    WriteMeshOptions wo;
    wo.vertex_colors = label_colors(labels);
    write_mesh((dir / name).string(), *poses[k], {{"label", labels.cast<double>()}}, wo);
    files.push_back(name);
  }
  write_text((dir / "segments.json").string(),
             nlohmann::json{{"format", "hskel-segments"}, {"version", 1}, {"poses", a.extract.in},
                            {"merge_chains", a.merge_chains}, {"weights", a.heat ? "heat" : "fitted"},
                            {"parts", parts}, {"files", files}}
                     .dump(1) +
                 "\n");
  std::printf("segmentation of %zu poses into %zu parts -> %s/segment_KK.ply\n", poses.size(), s.names.size(),
              dir.string().c_str());
}

}  // namespace

Command add_segment_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("segment", "Skeleton-driven segmentation of every pose (paper §4.3), as coloured PLYs");
  auto a = std::make_shared<SegmentArgs>();
  add_extract_flags(cmd, "segment", ctx.args, a->extract);
  cmd->add_flag("--merge-chains", a->merge_chains, "The bones of a chain through one-child joints are one part");
  cmd->add_flag("--heat", a->heat, "Label by the bone-heat weights instead of the fitted ones");
  return {cmd, [&ctx, a] { run_segment(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
