#include "extract_flags.h"

#include <algorithm>
#include <chrono>

#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"

namespace hskel::cli {
namespace {

const char* curvature_change_name(CurvatureChange c) {
  return c == CurvatureChange::largest ? "largest" : "mean";
}

// Whether the command line runs `COMMAND --paper`. The paper's options are the base that the other flags
// override, so they must be known before the flags bind their defaults, that is before the parse.
bool wants_paper(const std::vector<std::string>& args, const std::string& name) {
  const auto command = std::find(args.begin(), args.end(), name);
  return command != args.end() && std::find(command, args.end(), "--paper") != args.end();
}

}  // namespace

void add_extract_flags(CLI::App* cmd, const std::string& command, const std::vector<std::string>& args,
                       ExtractArgs& a) {
  a.scanned_paper = wants_paper(args, command);
  if (a.scanned_paper) a.options = ExtractOptions::paper();
  ExtractOptions& o = a.options;
  a.curvature_change = curvature_change_name(o.score.curvature_change);

  cmd->add_option("POSES", a.in, "Pose meshes, in order (at least 2)")->required()->expected(2, 100000);
  cmd->add_option("-o,--output", a.out, "Output directory (skeleton.json and inspection files)")->required();
  cmd->add_option("--source-vertex", a.source.vertex,
                  "Source vertex on the reference pose (default: automatic)");
  cmd->add_option("--source", a.source.point,
                  "Source point X,Y,Z on the reference pose (snapped to a vertex)");
  cmd->add_option("--reference", o.reference, "Index of the reference pose")->capture_default_str();
  cmd->add_option("--pose-sources", o.source.pose_sources,
                  "Explicit source vertex per pose (one per pose, -1 = map from the reference)")
      ->delimiter(',');
  cmd->add_flag("--no-refine", a.no_refine, "Skip the bone-length refinement (stage 7)");
  cmd->add_option("--threads", o.threads, "Threads for the per-pose stages and the optimiser (0: all cores)")
      ->capture_default_str();
  cmd->add_flag(
      "--paper", a.paper,
      "The paper's method: every hskel addition off (ExtractOptions::paper()); other flags still apply "
      "on top");

  // A tuning option with its default shown, or an off switch, under "Advanced".
  auto advanced = [cmd](const std::string& name, auto& value, const std::string& help) {
    return cmd->add_option(name, value, help)->capture_default_str()->group("Advanced");
  };
  auto advanced_off = [cmd](const std::string& name, bool& flag, const std::string& help) {
    return cmd->add_flag(name, flag, help)->group("Advanced");
  };
  // Stage 1: the source.
  advanced_off("--no-source-side", a.no_source_side,
               "A mapped source that reads the mirror pairs of extremities the other way round from the "
               "reference's stays where it was mapped, instead of moving to the reference's side");
  advanced_off(
      "--no-source-retry", a.no_source_retry,
      "A pose whose extremities do not match from its mapped source fails, instead of having its source "
      "mapped again from more samples");
  // Stages 2-3: the boundary constraints.
  advanced("--min-persistence", o.constraints.harmonic.min_persistence,
           "Relative persistence of an extremity");
  advanced("--cluster-radius", o.constraints.harmonic.cluster_radius,
           "Maxima closer than this to a higher one are one extremity, geodesic / sqrt(area)");
  advanced("--constraint-radius", o.constraints.harmonic.constraint_radius,
           "Radius of the constraint discs / sqrt(area); 0: single vertices");
  advanced("--constraint-max-edge", o.constraints.harmonic.constraint_max_edge,
           "Longest edge near a constraint disc when f is solved / disc radius (finer there); 0: off");
  advanced(
      "--mirror-tolerance", o.constraints.mirror_tolerance,
      "Descriptor difference below which extremities are mirror twins (one boundary value, shared joints)");
  advanced("--twin-distance-tolerance", o.constraints.twin_distance_tolerance,
           "Mirror twins' distances to the source differ by at most this fraction");
  advanced_off(
      "--distance-groups", a.distance_groups,
      "Extremities at similar distances from the source share a boundary value (the paper) instead of "
      "mirror twins only");
  advanced("--symmetry-tolerance", o.constraints.harmonic.symmetry_tolerance,
           "With --distance-groups: relative tolerance for symmetric boundary values");
  advanced("--max-extremity-mismatch", o.constraints.max_extremity_mismatch,
           "Largest relative mismatch of a matched extremity's distances on a pose");
  // Stage 4: the Reeb graph.
  advanced("--levels", o.reeb.num_levels, "Uniform isovalues of the Reeb graph");
  // Stage 5: isocurve correspondence.
  advanced("--curvature-window", o.correspondence.curvature_window,
           "Isocurves match within +-this many levels by their integrated Gaussian curvature; 0: same level");
  advanced_off("--no-limb-sections", a.no_limb_sections,
               "Limbs by the isocurves of f (the paper) instead of sections by distance from their tip");
  advanced("--limb-section-step", o.correspondence.limb_section_step,
           "Spacing of limb sections / sqrt(area)");
  advanced(
      "--limb-saddle-offset", o.correspondence.limb_saddle_offset,
      "Limb sections start at the loop of f this many level spacings past the split saddle; 0: at the first "
      "isocurve of f");
  advanced("--limb-growth", o.correspondence.limb_growth,
           "Limb sections go past the split saddle while their radius grows by less than this");
  // Stage 6a: the score along a branch.
  advanced("--curvature-change", a.curvature_change,
           "How D combines the poses' curvature changes: their mean, or the largest (the paper's, but for "
           "--curvature-outlier-poses)")
      ->check(CLI::IsMember({"mean", "largest"}));
  advanced("--curvature-outlier-poses", o.score.curvature_outlier_poses,
           "With --curvature-change largest, D ignores this many poses' largest curvature changes (0: the "
           "paper's largest change)");
  advanced("--curvature-smoothing", o.score.curvature_smoothing,
           "D compares the mean curvature smoothed at this scale / sqrt(area); 0: per vertex");
  advanced("--smoothing", o.score.smoothing,
           "Gaussian smoothing of D and A along a branch, arc length / sqrt(area); 0: off");
  advanced(
      "--articulation-weight", o.score.articulation_weight,
      "Weight of the articulation change A (the bend over the poses) in the score; 0: D alone (the paper)");
  advanced("--articulation-window", o.score.articulation_window,
           "A's windows before and after an isocurve, local radii");
  advanced("--articulation-scale", o.score.articulation_scale_degrees,
           "A that counts as much as the largest D, degrees");
  advanced("--end-margin", o.score.end_margin,
           "No joint within this many local radii of a branch end (its edge tapered, --end-margin-taper)");
  advanced("--end-margin-taper", o.score.end_margin_taper,
           "Half-width of the end margin's tapered edge, local radii; 0: a hard edge");
  advanced("--pointed-tip-ratio", o.score.pointed_tip_ratio,
           "A limb whose tip's radius is under this times its median radius measures its tip margin in the "
           "median radius; 0: off");
  // Stage 6b: joint detection.
  advanced("--joint-threshold", o.detection.threshold, "Fraction of the largest D a joint must reach");
  advanced("--suppression", o.detection.suppression,
           "Smallest distance between joints of a branch / sqrt(area)");
  // Stage 6c: joint placement.
  advanced(
      "--plateau", o.placement.plateau_fraction,
      "On a head's or body's branch a joint goes to the centre of the run where the score is within this "
      "fraction of its maximum; 0: at the maximum");
  advanced("--kink-reach", o.placement.kink_reach,
           "A joint moves at most this far (arc length / sqrt(area)) to where its branch bends; 0: off");
  advanced(
      "--chain-reach", o.placement.chain_reach,
      "On a branch with several joints, each moves at most this far (arc length / sqrt(area)) to where the "
      "whole chain is best cut into straight stretches; 0: they stay");
  advanced(
      "--bone-exit-radii", o.placement.bone_exit_radii,
      "A bone whose limb's centres lie more than this many local radii from it in some pose gets a joint "
      "between; 0: off");
  advanced("--bone-exit-split", o.placement.bone_exit_split_radii,
           "A bone-exit joint is added only where it brings both new bones within this many radii");
  advanced("--bone-exit-bend-range", o.placement.bone_exit_bend_range_degrees,
           "A bone-exit joint is added only where its bend varies by at least this over the poses, degrees");
  advanced("--rigid-bend", o.placement.rigid_bend_degrees,
           "A limb's joint is dropped where the limb's bend there varies by less than this over the poses, "
           "degrees; 0: off");
  // Stage 6d-e: junctions and the angle filter.
  advanced_off("--no-branch-roots", a.no_branch_roots,
               "No joint at the root of every limb leaving a junction (a hip)");
  advanced("--junction-merge", o.topology.junction_merge,
           "Junctions less than this many body radii apart along the body's axis are one joint");
  advanced("--junction-reach", o.topology.junction_reach,
           "A junction moves at most this many body radii from its Reeb node to where the axes meet");
  advanced("--angle-threshold", o.topology.angle_threshold_degrees, "Angle filter threshold, degrees");
  // Stage 7: refinement.
  advanced("--lambda", o.refine.fit.lambda, "Weight keeping joints near the Reeb graph");
  advanced("--fit-tolerance", o.refine.fit.function_tolerance,
           "Stage 7 stops when an iteration lowers the cost by less than this fraction");
  advanced("--fit-iterations", o.refine.fit.max_iterations, "Stage 7 stops after this many iterations");
}

void finish_extract_options(ExtractArgs& a) {
  if (a.paper != a.scanned_paper) throw InvalidInput("give --paper as a flag of its own, without a value");
  ExtractOptions& o = a.options;
  if (a.no_refine) o.refine.enabled = false;
  if (a.no_limb_sections) o.correspondence.limb_sections = false;
  if (a.distance_groups) o.constraints.twin_groups = false;
  if (a.no_source_side) o.source.correct_side = false;
  if (a.no_source_retry) o.source.retry = false;
  if (a.no_branch_roots) o.topology.branch_root_joints = false;
  o.score.curvature_change =
      a.curvature_change == "largest" ? CurvatureChange::largest : CurvatureChange::mean;
  std::string why;
  if (!o.is_valid(&why)) throw InvalidInput("extract options: " + why);
  if (o.reference >= static_cast<int>(a.in.size()))
    throw InvalidInput("--reference " + std::to_string(o.reference) + " is not a pose index");
  if (a.source.vertex < 0 && !a.source.point.empty()) parse_point(a.source.point);
}

ReadPoses read_poses(const ExtractArgs& a, const Reporter& reporter) {
  ReadPoses r;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& f : a.in) r.meshes.push_back(read_mesh(f, {}, reporter));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // No source given: extract_skeleton chooses one (and says which, and why).
  r.source = a.source.vertex >= 0 || !a.source.point.empty()
                 ? resolve_source(r.meshes[a.options.reference], a.source, reporter)
                 : -1;
  return r;
}

}  // namespace hskel::cli
