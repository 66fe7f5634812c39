// hskel extract POSES... -o DIR: the skeleton from several poses of one character (SPEC stages 1-7).
#include <chrono>
#include <memory>

#include "cli_support.h"
#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"

namespace hskel::cli {
namespace {

struct ExtractArgs {
  std::vector<std::string> in;
  std::string out;
  SourceArgs source;
  ExtractOptions options;
  // Flags that set an option away from its default, applied after the parse.
  bool no_refine = false, no_limb_sections = false, distance_groups = false;
  std::string curvature_change = "mean";
};

void run_extract_command(ExtractArgs& a, const Reporter& reporter) {
  ExtractOptions& o = a.options;
  if (a.no_refine) o.refine.enabled = false;
  if (a.no_limb_sections) o.correspondence.limb_sections = false;
  if (a.distance_groups) o.constraints.twin_groups = false;
  o.score.curvature_change =
      a.curvature_change == "largest" ? CurvatureChange::largest : CurvatureChange::mean;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Mesh> meshes;
  for (const auto& f : a.in) meshes.push_back(read_mesh(f, {}, reporter));
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.reference < 0 || o.reference >= static_cast<int>(meshes.size()))
    throw InvalidInput("--reference " + std::to_string(o.reference) + " is not a pose index");
  const Mesh& ref = meshes[o.reference];
  // No source given: extract_skeleton chooses one (and says which, and why).
  const int source =
      a.source.vertex >= 0 || !a.source.point.empty() ? resolve_source(ref, a.source, reporter) : -1;
  run_extract(a.in, meshes, source, o, a.out, read_s, reporter);
}

}  // namespace

Command add_extract_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("extract", "Skeleton from several poses of one character (SPEC stages 1-7)");
  auto a = std::make_shared<ExtractArgs>();
  ExtractOptions& o = a->options;
  cmd->add_option("POSES", a->in, "Pose meshes, in order (at least 2)")->required()->expected(2, 100000);
  cmd->add_option("-o,--output", a->out, "Output directory (skeleton.json and inspection files)")->required();
  cmd->add_option("--source-vertex", a->source.vertex,
                  "Source vertex on the reference pose (default: automatic)");
  cmd->add_option("--source", a->source.point,
                  "Source point X,Y,Z on the reference pose (snapped to a vertex)");
  cmd->add_option("--reference", o.reference, "Index of the reference pose")->capture_default_str();
  cmd->add_option("--levels", o.reeb.num_levels, "Uniform isovalues of the Reeb graph")
      ->capture_default_str();
  cmd->add_option("--min-persistence", o.constraints.harmonic.min_persistence,
                  "Relative persistence of an extremity")
      ->capture_default_str();
  cmd->add_option("--symmetry-tolerance", o.constraints.harmonic.symmetry_tolerance,
                  "With --distance-groups: relative tolerance for symmetric boundary values")
      ->capture_default_str();
  cmd->add_flag("--distance-groups", a->distance_groups,
                "Extremities at similar distances from the source share a boundary value (the paper) instead "
                "of mirror twins only");
  cmd->add_option("--twin-distance-tolerance", o.constraints.twin_distance_tolerance,
                  "Mirror twins' distances to the source differ by at most this fraction")
      ->capture_default_str();
  cmd->add_option("--constraint-radius", o.constraints.harmonic.constraint_radius,
                  "Radius of the constraint discs / sqrt(area); 0: single vertices")
      ->capture_default_str();
  cmd->add_option("--constraint-max-edge", o.constraints.harmonic.constraint_max_edge,
                  "Longest edge near a constraint disc when f is solved / disc radius (finer there); 0: off")
      ->capture_default_str();
  cmd->add_option("--joint-threshold", o.detection.threshold, "Fraction of the largest D a joint must reach")
      ->capture_default_str();
  cmd->add_option("--suppression", o.detection.suppression,
                  "Smallest distance between joints of a branch / sqrt(area)")
      ->capture_default_str();
  cmd->add_option(
         "--end-margin", o.score.end_margin,
         "No joint within this many local radii of a branch end (its edge tapered, --end-margin-taper)")
      ->capture_default_str();
  cmd->add_option("--end-margin-taper", o.score.end_margin_taper,
                  "Half-width of the end margin's tapered edge, local radii; 0: a hard edge")
      ->capture_default_str();
  cmd->add_option(
         "--pointed-tip-ratio", o.score.pointed_tip_ratio,
         "A limb whose tip's radius is under this times its median radius measures its tip margin in "
         "the median radius; 0: off")
      ->capture_default_str();
  cmd->add_option(
         "--curvature-change", a->curvature_change,
         "How D combines the poses' curvature changes: their mean, or the largest (the paper's, but for "
         "--curvature-outlier-poses)")
      ->check(CLI::IsMember({"mean", "largest"}))
      ->capture_default_str();
  cmd->add_option("--curvature-outlier-poses", o.score.curvature_outlier_poses,
                  "With --curvature-change largest, D ignores this many poses' largest curvature changes (0: "
                  "the paper's largest change)")
      ->capture_default_str();
  cmd->add_option("--curvature-smoothing", o.score.curvature_smoothing,
                  "D compares the mean curvature smoothed at this scale / sqrt(area); 0: per vertex")
      ->capture_default_str();
  cmd->add_option(
         "--mirror-tolerance", o.constraints.mirror_tolerance,
         "Descriptor difference below which extremities are mirror twins (one boundary value, shared "
         "joints)")
      ->capture_default_str();
  cmd->add_flag("--no-limb-sections", a->no_limb_sections,
                "Limbs by the isocurves of f (the paper) instead of sections by distance from their tip");
  cmd->add_option("--limb-section-step", o.correspondence.limb_section_step,
                  "Spacing of limb sections / sqrt(area)")
      ->capture_default_str();
  cmd->add_option(
         "--limb-saddle-offset", o.correspondence.limb_saddle_offset,
         "Limb sections start at the loop of f this many level spacings past the split saddle; 0: at "
         "the first isocurve of f")
      ->capture_default_str();
  cmd->add_option("--limb-growth", o.correspondence.limb_growth,
                  "Limb sections go past the split saddle while their radius grows by less than this")
      ->capture_default_str();
  cmd->add_option("--junction-merge", o.topology.junction_merge,
                  "Junctions less than this many body radii apart along the body's axis are one joint")
      ->capture_default_str();
  cmd->add_option(
         "--kink-reach", o.placement.kink_reach,
         "A joint moves at most this far (arc length / sqrt(area)) to where its branch bends; 0: off")
      ->capture_default_str();
  cmd->add_option("--chain-reach", o.placement.chain_reach,
                  "On a branch with several joints, each moves at most this far (arc length / sqrt(area)) to "
                  "where the whole chain is best cut into straight stretches; 0: they stay")
      ->capture_default_str();
  cmd->add_option(
         "--bone-exit-radii", o.placement.bone_exit_radii,
         "A bone whose limb's centres lie more than this many local radii from it in some pose gets a "
         "joint between; 0: off")
      ->capture_default_str();
  cmd->add_option("--bone-exit-split", o.placement.bone_exit_split_radii,
                  "A bone-exit joint is added only where it brings both new bones within this many radii")
      ->capture_default_str();
  cmd->add_option(
         "--bone-exit-bend-range", o.placement.bone_exit_bend_range_degrees,
         "A bone-exit joint is added only where its bend varies by at least this over the poses, degrees")
      ->capture_default_str();
  cmd->add_option("--plateau", o.placement.plateau_fraction,
                  "On a head's or body's branch a joint goes to the centre of the run where the score is "
                  "within this fraction of its maximum; 0: at the maximum")
      ->capture_default_str();
  cmd->add_option("--rigid-bend", o.placement.rigid_bend_degrees,
                  "A limb's joint is dropped where the limb's bend there varies by less than this over the "
                  "poses, degrees; 0: off")
      ->capture_default_str();
  cmd->add_option("--junction-reach", o.topology.junction_reach,
                  "A junction moves at most this many body radii from its Reeb node to where the axes meet")
      ->capture_default_str();
  cmd->add_option("--angle-threshold", o.topology.angle_threshold_degrees, "Angle filter threshold, degrees")
      ->capture_default_str();
  cmd->add_option("--lambda", o.refine.fit.lambda, "Weight keeping joints near the Reeb graph")
      ->capture_default_str();
  cmd->add_option("--fit-tolerance", o.refine.fit.function_tolerance,
                  "Stage 7 stops when an iteration lowers the cost by less than this fraction")
      ->capture_default_str();
  cmd->add_flag("--no-refine", a->no_refine, "Skip the bone-length refinement (stage 7)");
  cmd->add_option("--pose-sources", o.source.pose_sources,
                  "Explicit source vertex per pose (one per pose, -1 = map from the reference)")
      ->delimiter(',');
  return {cmd, [&ctx, a] { run_extract_command(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
