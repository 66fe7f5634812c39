#include "extract_options_json.h"

#include <algorithm>
#include <initializer_list>
#include <string>

namespace hskel::io_detail {
namespace {

using io_detail::read;
using nlohmann::json;

// The fields of a CholeskySolverOptions at `at` (see for_each_field).
template <class S, class F>
void solver_fields(S& s, const std::string& at, F& field) {
  field(at + "/backend", s.backend);
  field(at + "/cholmod_min_size", s.cholmod_min_size);
  field(at + "/singular_pivot_tolerance", s.singular_pivot_tolerance);
}

// Walks every field of `o` as field(path, value), path being the field's place in the options object
// ("score/end_margin"). The one list of the fields, for the writer and the reader alike; O is ExtractOptions
// or const ExtractOptions.
template <class O, class F>
void for_each_field(O& o, F&& field) {
  field("reference", o.reference);
  field("threads", o.threads);
  field("keep_geometry", o.keep_geometry);

  field("source/pose_sources", o.source.pose_sources);
  auto& m = o.source.map;
  field("source/map/farthest_samples", m.farthest_samples);
  field("source/map/tip_persistence", m.tip_persistence);
  field("source/map/quantiles", m.quantiles);
  field("source/map/tip_snap", m.tip_snap);
  field("source/map/tip_cluster_radius", m.tip_cluster_radius);
  field("source/map/pair_tolerance", m.pair_tolerance);
  field("source/map/head_radius", m.head_radius);
  field("source/map/pair_bulk_tolerance", m.pair_bulk_tolerance);
  field("source/map/retry_samples", m.retry_samples);
  field("source/map/midline_tolerance", m.midline_tolerance);
  field("source/map/end_radius", m.end_radius);
  field("source/map/bulk_radii", m.bulk_radii);
  field("source/map/refine_samples", m.refine_samples);
  field("source/map/refine_radius", m.refine_radius);
  field("source/map/candidate_samples", m.candidate_samples);
  field("source/map/candidate_fit_ratio", m.candidate_fit_ratio);
  field("source/correct_side", o.source.correct_side);
  field("source/retry", o.source.retry);

  auto& h = o.constraints.harmonic;
  field("constraints/harmonic/min_persistence", h.min_persistence);
  field("constraints/harmonic/cluster_radius", h.cluster_radius);
  field("constraints/harmonic/symmetry_tolerance", h.symmetry_tolerance);
  field("constraints/harmonic/constraint_radius", h.constraint_radius);
  field("constraints/harmonic/constraint_max_edge", h.constraint_max_edge);
  field("constraints/harmonic/geodesic/t_factor", h.geodesic.t_factor);
  field("constraints/harmonic/geodesic/own_poisson_solver", h.geodesic.own_poisson_solver);
  solver_fields(h.geodesic.solver, "constraints/harmonic/geodesic/solver", field);
  solver_fields(h.solver, "constraints/harmonic/solver", field);
  field("constraints/max_extremity_mismatch", o.constraints.max_extremity_mismatch);
  field("constraints/twin_groups", o.constraints.twin_groups);
  field("constraints/mirror_tolerance", o.constraints.mirror_tolerance);
  field("constraints/twin_distance_tolerance", o.constraints.twin_distance_tolerance);

  field("reeb/num_levels", o.reeb.num_levels);
  field("reeb/include_critical_levels", o.reeb.include_critical_levels);
  field("reeb/critical_level_offset", o.reeb.critical_level_offset);

  auto& c = o.correspondence;
  field("correspondence/curvature_window", c.curvature_window);
  field("correspondence/limb_sections", c.limb_sections);
  field("correspondence/limb_section_step", c.limb_section_step);
  field("correspondence/limb_saddle_offset", c.limb_saddle_offset);
  field("correspondence/limb_growth", c.limb_growth);

  auto& s = o.score;
  field("score/curvature_change", s.curvature_change);
  field("score/curvature_outlier_poses", s.curvature_outlier_poses);
  field("score/curvature_smoothing", s.curvature_smoothing);
  field("score/smoothing", s.smoothing);
  field("score/articulation_weight", s.articulation_weight);
  field("score/articulation_window", s.articulation_window);
  field("score/articulation_tip_window", s.articulation_tip_window);
  field("score/articulation_scale_degrees", s.articulation_scale_degrees);
  field("score/end_margin", s.end_margin);
  field("score/end_margin_taper", s.end_margin_taper);
  field("score/pointed_tip_ratio", s.pointed_tip_ratio);

  field("detection/suppression", o.detection.suppression);
  field("detection/threshold", o.detection.threshold);

  auto& p = o.placement;
  field("placement/plateau_fraction", p.plateau_fraction);
  field("placement/kink_reach", p.kink_reach);
  field("placement/chain_reach", p.chain_reach);
  field("placement/bone_exit_radii", p.bone_exit_radii);
  field("placement/bone_exit_split_radii", p.bone_exit_split_radii);
  field("placement/bone_exit_bend_range_degrees", p.bone_exit_bend_range_degrees);
  field("placement/rigid_bend_degrees", p.rigid_bend_degrees);

  auto& t = o.topology;
  field("topology/branch_root_joints", t.branch_root_joints);
  field("topology/junction_merge", t.junction_merge);
  field("topology/junction_reach", t.junction_reach);
  field("topology/angle_threshold_degrees", t.angle_threshold_degrees);

  auto& f = o.refine.fit;
  field("refine/enabled", o.refine.enabled);
  field("refine/fit/lambda", f.lambda);
  field("refine/fit/max_iterations", f.max_iterations);
  field("refine/fit/function_tolerance", f.function_tolerance);
  field("refine/fit/max_points_per_curve", f.max_points_per_curve);
  field("refine/fit/max_curves_per_bone", f.max_curves_per_bone);
  field("refine/fit/num_threads", f.num_threads);
}

// Enums by name.
const char* name(CurvatureChange c) { return c == CurvatureChange::mean ? "mean" : "largest"; }
const char* name(SolverBackend b) {
  switch (b) {
    case SolverBackend::automatic:
      return "automatic";
    case SolverBackend::simplicial_ldlt:
      return "simplicial_ldlt";
    case SolverBackend::cholmod:
      return "cholmod";
  }
  return "unknown";
}

template <class T>
json value(const T& v) {
  return json(v);
}
json value(CurvatureChange c) { return name(c); }
json value(SolverBackend b) { return name(b); }

// `v` as the value of `values` whose name it is.
template <class E>
void read_enum(const json& v, const JsonPlace& place, std::initializer_list<E> values, E& out) {
  std::string s;
  read(v, place, s);
  std::string known;
  for (E e : values) {
    if (s == name(e)) {
      out = e;
      return;
    }
    known += (known.empty() ? "" : ", ") + std::string(name(e));
  }
  place.fail("unknown value '" + s + "' (one of " + known + ")");
}

void read(const json& v, const JsonPlace& place, CurvatureChange& out) {
  read_enum(v, place, {CurvatureChange::mean, CurvatureChange::largest}, out);
}

void read(const json& v, const JsonPlace& place, SolverBackend& out) {
  read_enum(v, place, {SolverBackend::automatic, SolverBackend::simplicial_ldlt, SolverBackend::cholmod},
            out);
}

}  // namespace

json extract_options_json(const ExtractOptions& options) {
  json j = json::object();
  for_each_field(
      options, [&](const std::string& path, const auto& v) { j[json::json_pointer("/" + path)] = value(v); });
  return j;
}

ExtractOptions read_extract_options(const json& object, const JsonPlace& place) {
  ExtractOptions o;
  for_each_field(o, [&](const std::string& path, auto& v) {
    const json* at = &object;
    JsonPlace where = place;
    for (size_t begin = 0; begin <= path.size();) {
      const size_t end = std::min(path.find('/', begin), path.size());
      const std::string key = path.substr(begin, end - begin);
      at = &member(*at, where, key);
      where = where / key;
      begin = end + 1;
    }
    read(*at, where, v);
  });
  return o;
}

}  // namespace hskel::io_detail
