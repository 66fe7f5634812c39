#include "hskel/skeleton/extract_options.h"

#include <cmath>

namespace hskel {

ExtractOptions ExtractOptions::paper() {
  ExtractOptions o;
  o.source.correct_side = false;
  o.source.retry = false;
  o.constraints.harmonic.constraint_radius = 0.0;  // single-vertex constraints
  o.constraints.harmonic.constraint_max_edge = 0.0;
  o.constraints.twin_groups = false;  // distance groups
  o.correspondence.limb_sections = false;
  o.score.curvature_change = CurvatureChange::largest;
  o.score.curvature_outlier_poses = 0;
  o.score.curvature_smoothing = 0.0;
  o.score.articulation_weight = 0.0;
  o.score.end_margin = 0.0;
  o.score.end_margin_taper = 0.0;
  o.score.pointed_tip_ratio = 0.0;
  o.placement.plateau_fraction = 0.0;
  o.placement.kink_reach = 0.0;
  o.placement.chain_reach = 0.0;
  o.placement.bone_exit_radii = 0.0;
  o.placement.rigid_bend_degrees = 0.0;
  o.topology.branch_root_joints = false;
  o.topology.junction_merge = 0.0;
  o.topology.junction_reach = 0.0;
  return o;
}

bool ExtractOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  auto finite_at_least = [](double x, double lo) { return std::isfinite(x) && x >= lo; };
  std::string sub;
  if (!constraints.harmonic.is_valid(&sub)) return fail("constraints.harmonic: " + sub);
  if (!source.map.is_valid(&sub)) return fail("source.map: " + sub);
  if (!reeb.is_valid(&sub)) return fail("reeb: " + sub);
  if (!refine.fit.is_valid(&sub)) return fail("refine.fit: " + sub);
  if (reference < 0) return fail("reference must be >= 0");
  if (threads < 0) return fail("threads must be >= 0 (0: all cores)");
  for (int v : source.pose_sources)
    if (v < -1)
      return fail("source.pose_sources: a vertex index must be >= 0, or -1 to map it from the reference");

  const auto& c = constraints;
  if (!(c.max_extremity_mismatch > 0.0)) return fail("constraints.max_extremity_mismatch must be > 0");
  if (!finite_at_least(c.mirror_tolerance, 0.0)) return fail("constraints.mirror_tolerance must be >= 0");
  if (!finite_at_least(c.twin_distance_tolerance, 0.0))
    return fail("constraints.twin_distance_tolerance must be finite and >= 0");

  const auto& r = correspondence;
  if (r.curvature_window < 0) return fail("correspondence.curvature_window must be >= 0");
  if (!(r.limb_section_step > 0.0 && r.limb_section_step < 0.1))
    return fail("correspondence.limb_section_step must be in (0, 0.1)");
  if (!finite_at_least(r.limb_growth, 0.0)) return fail("correspondence.limb_growth must be >= 0");
  if (!(r.limb_saddle_offset >= 0.0 && r.limb_saddle_offset <= 20.0))
    return fail("correspondence.limb_saddle_offset must be in [0, 20] level spacings");

  const auto& s = score;
  if (s.curvature_outlier_poses < 0) return fail("score.curvature_outlier_poses must be >= 0");
  if (!finite_at_least(s.curvature_smoothing, 0.0))
    return fail("score.curvature_smoothing must be finite and >= 0");
  if (!finite_at_least(s.smoothing, 0.0)) return fail("score.smoothing must be finite and >= 0");
  if (!finite_at_least(s.articulation_weight, 0.0))
    return fail("score.articulation_weight must be finite and >= 0");
  if (!(s.articulation_window > 0.0) || !(s.articulation_scale_degrees > 0.0))
    return fail("score.articulation_window and score.articulation_scale_degrees must be > 0");
  if (!(s.articulation_tip_window > 0.0 && s.articulation_tip_window <= 1.0))
    return fail("score.articulation_tip_window must be in (0, 1]");
  if (!finite_at_least(s.end_margin, 0.0)) return fail("score.end_margin must be finite and >= 0");
  if (!(s.end_margin_taper >= 0.0 && s.end_margin_taper <= s.end_margin))
    return fail("score.end_margin_taper must be in [0, score.end_margin]");
  if (!finite_at_least(s.pointed_tip_ratio, 0.0))
    return fail("score.pointed_tip_ratio must be finite and >= 0");

  if (!(detection.suppression > 0.0)) return fail("detection.suppression must be > 0");
  if (!finite_at_least(detection.threshold, 0.0)) return fail("detection.threshold must be >= 0");

  const auto& p = placement;
  if (!(p.plateau_fraction >= 0.0 && p.plateau_fraction < 1.0))
    return fail("placement.plateau_fraction must be in [0, 1)");
  if (!finite_at_least(p.kink_reach, 0.0) || !finite_at_least(p.chain_reach, 0.0))
    return fail("placement.kink_reach and placement.chain_reach must be >= 0");
  if (!finite_at_least(p.bone_exit_radii, 0.0))
    return fail("placement.bone_exit_radii must be finite and >= 0");
  if (!finite_at_least(p.bone_exit_split_radii, 0.0))
    return fail("placement.bone_exit_split_radii must be >= 0");
  if (!(p.bone_exit_bend_range_degrees >= 0.0 && p.bone_exit_bend_range_degrees <= 180.0))
    return fail("placement.bone_exit_bend_range_degrees must be in [0, 180]");
  if (!(p.rigid_bend_degrees >= 0.0 && p.rigid_bend_degrees <= 180.0))
    return fail("placement.rigid_bend_degrees must be in [0, 180]");

  const auto& t = topology;
  if (!finite_at_least(t.junction_merge, 0.0)) return fail("topology.junction_merge must be >= 0");
  if (!finite_at_least(t.junction_reach, 0.0)) return fail("topology.junction_reach must be >= 0");
  if (!(t.angle_threshold_degrees > 0.0 && t.angle_threshold_degrees <= 180.0))
    return fail("topology.angle_threshold_degrees must be in (0, 180]");
  return true;
}

}  // namespace hskel
