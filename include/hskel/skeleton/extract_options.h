// Options of the skeleton extraction (extract_skeleton.h), one group per stage of the pipeline
// (docs/pipeline.md). Each field says what it is, its unit, what 0 (or false) does, and where it comes from:
// [paper §x] for the paper's method (as restated in SPEC.md), [hskel] for an addition of this project.
// ExtractOptions::paper() switches every addition off. Lengths "/ sqrt(area)" are fractions of the square
// root of the reference's surface area; "local radii" are an isocurve's length / 2 pi. Why each default is
// what it is, measured: docs/tuning-log.md.
#pragma once

#include <string>
#include <vector>

#include "hskel/harmonic/harmonic_field.h"
#include "hskel/reeb/reeb_graph.h"
#include "hskel/skeleton/fit_joints.h"
#include "hskel/skeleton/map_source.h"

namespace hskel {

// How the curvature change D combines the poses' changes at an isocurve.
enum class CurvatureChange {
  mean,    // their mean [hskel]
  largest  // the largest, but for `curvature_outlier_poses` [paper §3.5 with 0 outliers]
};

struct ExtractOptions {
  int reference = 0;  // index of the reference pose [paper §3.1]
  // Threads for every stage that works per pose, and for the optimiser (0: all cores). The reporter is only
  // called from the calling thread.
  int threads = 0;
  // The result keeps every pose's operators and geodesic solver (ExtractResult::geometry) for later stages, such as
  // build_rig; false: they are freed with the extraction.
  bool keep_geometry = false;

  // Stage 1: the source point on every pose [paper §3.2].
  struct Source {
    // Explicit source vertex per pose: empty, or one entry per pose (-1: map it from the reference). The
    // reference's entry, when >= 0, is its source (an error when another one is given as well).
    std::vector<int> pose_sources;
    MapSourceOptions map;  // the descriptor mapping and the automatic choice (map_source.h)
    // A mapped source that reads the mirror pairs of extremities the other way round from the reference's
    // moves to the reference's side of the symmetry plane (correct_source_side.h) [hskel]. false: kept where
    // it was mapped.
    bool correct_side = true;
    // A pose whose extremities do not match from its mapped source has it mapped again from the tips of
    // map.retry_samples samples [hskel]. false: the extraction fails there.
    bool retry = true;
  } source;

  // Stages 2-3: the reference's boundary constraints, matched on every pose, and the harmonic fields [paper
  // §3.3].
  struct Constraints {
    HarmonicFieldOptions harmonic;  // extremities, boundary values, constraint discs (harmonic_field.h)
    double max_extremity_mismatch =
        0.5;  // largest relative mismatch of a matched extremity's distances [paper §3.3]
    // Symmetry groups: true, mirror twins only, each pair one boundary value (group_mirror_twins.h) [hskel];
    // false, extremities at similar distances from the source (harmonic.symmetry_tolerance) [paper §3.3].
    bool twin_groups = true;
    // Extremities whose distance descriptors differ by less than this (relative) are mirror twins, and their
    // leaf branches share joints [paper §3.5: symmetric branches share joints]. 0: no twins.
    double mirror_tolerance = 0.05;
    double twin_distance_tolerance =
        0.1;  // twins' distances to the source differ by at most this (relative) [hskel]
  } constraints;

  ReebGraphOptions reeb;  // stage 4: levels and critical levels (reeb_graph.h) [paper §3.4]

  // Stage 5: isocurve correspondence along every branch.
  struct Correspondence {
    int curvature_window =
        2;  // search +-this many uniform levels for the best ∫K dl match; 0: same level [paper §3.4]
    // Limbs (leaf branches) are cut by limb sections, level sets of the distance from their tip
    // (limb_sections.h) [hskel]. false: the isocurves of f everywhere [paper §3.4].
    bool limb_sections = true;
    double limb_section_step = 0.004;  // spacing of limb sections / sqrt(area) [hskel]
    // Limb sections start at the loop of f this many uniform level spacings past the limb's split saddle
    // [hskel]. 0: at the limb's first isocurve of f common to every pose.
    double limb_saddle_offset = 1.5;
    // ... and go on towards the body while their radius stays within (1 + this) of the radius there [hskel].
    double limb_growth = 0.25;
  } correspondence;

  // Stage 6a: the branch profiles. The score of an isocurve is S = D / max D + articulation_weight x A /
  // articulation_scale_degrees, smoothed along the branch and weighted by the end margins.
  struct Score {
    CurvatureChange curvature_change = CurvatureChange::mean;  // [hskel]; largest [paper §3.5]
    int curvature_outlier_poses =
        1;  // with `largest`, D skips this many largest changes [hskel]; 0: [paper §3.5]
    // D compares the mean curvature smoothed by one heat step at this scale / sqrt(area) (heat_smooth.h)
    // [hskel]. 0: the per-vertex mean curvature [paper §3.5].
    double curvature_smoothing = 0.01;
    double smoothing =
        0.012;  // Gaussian smoothing of D and A along the branch, arc length / sqrt(area) [SPEC]; 0: off
    // Weight of the articulation change A: the largest angle over the poses between the branch's direction
    // after an isocurve and the reference's, the directions before it aligned [hskel]. 0: D alone [paper
    // §3.5].
    double articulation_weight = 1.0;
    double articulation_window = 2.0;  // A's windows before and after an isocurve, local radii [hskel]
    double articulation_tip_window =
        0.75;  // on a limb the window towards the tip may be this fraction of it [hskel]
    double articulation_scale_degrees = 60.0;  // A that counts as much as the largest D, degrees [hskel]
    // No joint within this many local radii of a branch end, where caps and junctions change shape whatever
    // the articulation (end_margins.h) [hskel]. 0: no margin.
    double end_margin = 1.5;
    double end_margin_taper =
        0.75;  // half-width of the margin's smooth edge, local radii [hskel]; 0: a hard edge
    // A limb whose tip's radius is under this times its median radius (a horn) measures its tip margin in the
    // median radius [hskel]. 0: local radii everywhere.
    double pointed_tip_ratio = 0.25;
  } score;

  // Stage 6b: joint detection, the local maxima of the score along each branch [paper §3.5].
  struct Detection {
    double suppression = 0.08;  // maxima at least this far apart, arc length / sqrt(area) [paper §3.5]
    double threshold = 0.3;     // least score of a joint (S of the largest D is 1) [paper §3.5]
  } detection;

  // Stage 6c: the joint placement passes, run in order on each branch's maxima (placement_passes.h) [hskel].
  struct Placement {
    // On a branch cut by isocurves of f, a maximum moves to the centre of the run where the score is within
    // this fraction of its own (plateau_centres.h) [hskel]. 0: off.
    double plateau_fraction = 0.2;
    // A joint moves at most this far, arc length / sqrt(area), to where its branch bends (place_at_kinks.h)
    // [hskel].
    double kink_reach = 0.02;
    double chain_reach =
        0.06;  // the same for the joints of a branch with several, placed together; both 0: off
    // A bone whose centres leave it by more than this many local radii in some pose gets a joint where that
    // helps (worst_exiting_bone.h) [hskel]. 0: off (also off when kink_reach and chain_reach are both 0).
    double bone_exit_radii = 1.15;
    double bone_exit_split_radii = 0.5;  // ... only where both new bones come within this many radii
    double bone_exit_bend_range_degrees =
        10.0;  // ... and the bend there varies by at least this over the poses
    // A limb's joint is dropped where the limb's bend there varies by less than this over the poses, degrees
    // (drop_rigid_joints.h) [hskel]. 0: off.
    double rigid_bend_degrees = 6.0;
  } placement;

  // Stage 6d-e: junctions, branch roots and the angle filter.
  struct Topology {
    // Every limb leaving a junction gets a joint at its first corresponding isocurve (a hip) [hskel]. false:
    // off.
    bool branch_root_joints = true;
    // An inner branch shorter than this many body radii is collapsed, its junctions one joint [hskel]. 0:
    // off.
    double junction_merge = 1.0;
    // A junction moves to where its branches' axes meet, at most this many body radii from its Reeb node
    // [hskel]. 0: at the Reeb node [paper §3.5].
    double junction_reach = 0.75;
    double angle_threshold_degrees =
        160.0;  // a valence-2 joint straighter than this in every pose goes [paper §3.5]
  } topology;

  // Stage 7: refinement with equal bone lengths (fit_joints.h) [paper §3.6].
  struct Refine {
    bool enabled = true;   // false: the joints stay on the Reeb graph
    FitJointsOptions fit;  // its num_threads is replaced by `threads`
  } refine;

  // The paper's method as SPEC.md restates it: every [hskel] addition above off.
  static ExtractOptions paper();

  bool is_valid(std::string* why) const;
};

}  // namespace hskel
