// The extraction's driver: the method's stages in order (docs/pipeline.md), each in its own file pair beside
// this one.
#include "hskel/skeleton/extract_skeleton.h"

#include <chrono>
#include <string>

#include "angle_filter.h"
#include "assemble_joints.h"
#include "branch_profiles.h"
#include "correspond_isocurves.h"
#include "detect_joints.h"
#include "harmonic_fields.h"
#include "hskel/reeb/resample_isocurve.h"
#include "map_pose_sources.h"
#include "pipeline.h"
#include "place_junctions.h"
#include "placement_passes.h"
#include "reeb_trees.h"
#include "refine_joints.h"
#include "validate_extraction.h"

namespace hskel {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// What the result reports of stages 1-5 besides the joints.
void report_stages(const PoseSources& sources, HarmonicFields& fields, ReebTrees& trees,
                   const std::vector<BranchProfile>& profiles, const Correspondence& corr, int R,
                   ExtractResult& res) {
  res.source_choice = sources.choice;
  res.constraints = fields.constraints;
  res.poses.resize(fields.pose.size());
  for (size_t k = 0; k < fields.pose.size(); ++k) {
    const PoseConstraints& pc = fields.pose[k];
    PoseReport& pr = res.poses[k];
    pr.source_vertex = pc.source.vertex;
    pr.source_method = pc.source.method;
    pr.source_error = pc.source.error;
    pr.extremity_vertices = pc.extremity_vertices;
    pr.extremity_mismatch = pc.extremity_mismatch;
    pr.excluded_vertices = pc.excluded_vertices;
    pr.reeb_nodes = static_cast<int>(trees.graph[k].nodes.size());
    pr.reeb_key_nodes = static_cast<int>(trees.graph[k].key_nodes.size());
    pr.reeb_loops = trees.graph[k].num_loops;
    pr.contracted_branches = trees.contracted[k];
  }
  res.branches = trees.branches;
  for (const auto& b : trees.tree[R].branches) res.branch_parent.push_back(b.parent);
  res.branch_profile.resize(profiles.size());
  for (size_t b = 0; b < profiles.size(); ++b)
    for (size_t t = 0; t < corr.branch[b].size(); ++t) {
      ExtractResult::ProfileSample ps{corr.branch[b][t].value, profiles[b].arc[t], profiles[b].D[t],
                                      profiles[b].A[t], profiles[b].score[t], corr.branch[b][t].curve[R]->center,
                                      {}};
      for (const Isocurve* c : corr.branch[b][t].curve)
        ps.curve.push_back(resample_isocurve(*c, ExtractResult::kProfileCurvePoints));
      res.branch_profile[b].push_back(std::move(ps));
    }
}

}  // namespace

const char* to_string(JointKind kind) {
  switch (kind) {
    case JointKind::root:
      return "root";
    case JointKind::junction:
      return "junction";
    case JointKind::joint:
      return "joint";
    case JointKind::tip:
      return "tip";
  }
  return "unknown";
}

ExtractResult extract_skeleton(const std::vector<const Mesh*>& poses, int source_vertex,
                               const ExtractOptions& options, const Reporter& reporter) {
  const int reference_source = validate_extraction(poses, source_vertex, options);
  const auto t_total = Clock::now();
  ExtractResult res;

  // Operators and factorisations, once per pose.
  auto t0 = Clock::now();
  PipelinePoses p = pipeline_poses(poses, options);
  reporter.progress("operators", 1.0);
  res.timings.harmonic += seconds_since(t0);

  // 1. The source on every pose.
  t0 = Clock::now();
  const PoseSources sources = map_pose_sources(p, reference_source, options, reporter);
  reporter.progress("map source", 1.0);
  res.timings.map_source = seconds_since(t0);

  // 2-3. The reference's constraints, matched on every pose; the harmonic function of every pose.
  t0 = Clock::now();
  HarmonicFields fields = harmonic_fields(p, sources, options, reporter);
  reporter.progress("harmonic", 1.0);
  res.timings.harmonic += seconds_since(t0);

  // 4. Reeb graphs, their trees, the topological filter.
  t0 = Clock::now();
  ReebTrees trees = reeb_trees(p, fields, options, reporter);
  res.timings.reeb = seconds_since(t0);

  // 5. Corresponding isocurves along every branch (limb sections on the limbs).
  t0 = Clock::now();
  const Correspondence corr = correspond_isocurves(p, fields, trees, options, reporter);
  fields.release_distances();

  // 6. Joints: the branch profiles, the paper's maxima placed by the passes, the joint tree with its
  // junctions, the angle filter.
  const std::vector<BranchProfile> profiles = branch_profiles(p, corr, options.score);
  std::vector<BranchChain> chains = branch_chains(p, corr, profiles);
  const auto passes = placement_passes(options.placement);
  for (BranchChain& chain : chains) detect_and_place(chain, passes, options.detection, p.N, reporter);
  JointLayout layout = assemble_joints(
      p, trees, corr, joint_levels(chains, p, corr, trees, options.topology.branch_root_joints),
      collapse_short_branches(p, trees, corr, options.topology.junction_merge, reporter), options.topology);
  place_junctions(layout, p, trees, corr, profiles, options.topology.junction_reach);
  angle_filter(layout.joints, p.N, options.topology.angle_threshold_degrees, reporter);
  NumberedJoints numbered = number_joints(layout.joints, p.N);
  res.timings.joints = seconds_since(t0);

  // 7. Refinement with equal bone lengths.
  t0 = Clock::now();
  RefinedJoints refined = refine_joints(layout.joints, numbered, corr, options.refine, options.threads);
  res.timings.optimise = seconds_since(t0);

  report_stages(sources, fields, trees, profiles, corr, p.R, res);
  res.joints = std::move(numbered.joints);
  res.initial_positions = std::move(numbered.positions);
  res.positions = std::move(refined.positions);
  res.bone_length = std::move(refined.bone_length);
  res.bone_length_spread = refined.bone_length_spread;
  res.fit = std::move(refined.fit);
  res.reeb = std::move(trees.graph);
  res.f = std::move(fields.f);
  res.reference = p.R;
  if (options.keep_geometry) res.geometry = std::make_shared<const std::vector<PoseGeometry>>(std::move(p.geo));
  res.timings.total = seconds_since(t_total);
  reporter.info(std::to_string(res.joints.size()) + " joints, " + std::to_string(res.branches.size()) +
                " branches, bone-length spread " + std::to_string(res.bone_length_spread));
  return res;
}

}  // namespace hskel
