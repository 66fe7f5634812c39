#include "harmonic_fields.h"

#include <algorithm>
#include <string>

#include "correct_source_side.h"
#include "group_mirror_twins.h"
#include "hskel/core/error.h"
#include "hskel/core/parallel_for.h"

namespace hskel {
namespace {

// The reference's extremities (persistent maxima of its Poisson field) and their symmetry groups, and the
// reference side of the matching.
void reference_constraints(const PipelinePoses& p, int source, const ExtractOptions& options,
                           HarmonicFields& out, const Reporter& reporter) {
  const PoseGeometry& ref = p.geo[p.R];
  const HarmonicFieldOptions& h = options.constraints.harmonic;
  {
    const Eigen::VectorXd poisson = poisson_field(p.reference(), ref.ops, source, h);
    out.constraints =
        find_extremities(p.reference(), ref.ops, poisson, source, ref.geodesic->distance({source}), h);
  }
  if (out.constraints.empty()) throw InvalidInput("the reference pose has no extremity");
  // The extremities' distance fields on the reference: the twin grouping's descriptors, then the matching's.
  std::vector<Eigen::VectorXd> fields;
  if (options.constraints.twin_groups) {
    std::vector<Eigen::VectorXd> descriptors;
    for (const auto& e : out.constraints) {
      fields.push_back(ref.geodesic->distance({e.vertex}));
      descriptors.push_back(distance_quantiles(ref, fields.back(), options.source.map.quantiles));
    }
    group_mirror_twins(out.constraints, descriptors, options.constraints.mirror_tolerance,
                       options.constraints.twin_distance_tolerance);
  }
  int groups = 0;
  for (const auto& e : out.constraints) groups = std::max(groups, e.symmetry_group + 1);
  reporter.info("reference: " + std::to_string(out.constraints.size()) + " extremities in " +
                std::to_string(groups) + " symmetry groups");
  out.reference = reference_extremities(ref, source, out.constraints, options.source.map.quantiles,
                                        options.constraints.mirror_tolerance, std::move(fields));
}

// Matches a pose of its own triangulation to the reference's extremities, mapping its source again from more
// samples when they do not match from the mapped one (an expected outcome for a source mapped to the wrong
// place), and moving a mapped source that reads the mirror pairs the other way round to the reference's side.
void match_pose(const PipelinePoses& p, int k, const HarmonicFields& fields, const SourceMapper& mapper,
                const SourceMapper& remapper, const ExtractOptions& options, PoseConstraints& pc) {
  const ReferenceExtremities& ref_ext = fields.reference;
  const PoseGeometry& geo = p.geo[k];
  auto attempt = [&](int source) {
    return try_match_extremities(ref_ext, geo, source, options.constraints.harmonic,
                                 options.constraints.max_extremity_mismatch, pose_name(k),
                                 options.source.map.quantiles);
  };
  ExtremityMatchOutcome first = attempt(pc.source.vertex);
  if (!first.match) {
    if (pc.source.method != SourceMethod::descriptor || !options.source.retry)
      throw InvalidInput(first.failure);
    const SourceMatch remapped = remapper.map(geo);
    ExtremityMatchOutcome second = attempt(remapped.vertex);
    if (!second.match)
      throw InvalidInput(
          first.failure + "; its source (vertex " + std::to_string(pc.source.vertex) +
          ", mapped with descriptor error " + std::to_string(pc.source.error) +
          ") may be off, and mapped again (vertex " + std::to_string(remapped.vertex) +
          ") the extremities did not match either: give this pose's source with --pose-sources");
    pc.remapped_from = pc.source.vertex;
    pc.source.vertex = remapped.vertex;
    pc.source.error = remapped.descriptor_error;
    first = std::move(second);
  }
  pc.match = std::move(*first.match);
  if (pc.source.method == SourceMethod::descriptor) {
    bool moved = false;
    if (options.source.correct_side) {
      const SourceSide side = correct_source_side(ref_ext, geo, pc.source.vertex, pc.match,
                                                  [&](int v) { return mapper.refine(geo, v).vertex; });
      if (side.moved) {
        moved = true;
        pc.moved_from = pc.source.vertex;
        pc.source.vertex = side.vertex;
        pc.source.method = SourceMethod::descriptor_other_side;
        pc.match = match_extremities(ref_ext, geo, pc.source.vertex, options.constraints.harmonic,
                                     options.constraints.max_extremity_mismatch, pose_name(k),
                                     options.source.map.quantiles);
      }
    }
    if (pc.remapped_from >= 0 && !moved) pc.source.method = SourceMethod::descriptor_mapped_again;
  }
  pc.extremity_vertices = pc.match.vertices;
  pc.extremity_mismatch = pc.match.max_mismatch;
  pc.mirror_swaps = pc.match.mirror_swaps;
  pc.separated = pc.match.separated;
}

// The constraints of pose k, on the reference's extremities.
void constrain_pose(const PipelinePoses& p, int k, const HarmonicFields& fields, const SourceMapper& mapper,
                    const SourceMapper& remapper, const ExtractOptions& options, PoseConstraints& pc) {
  const Mesh& m = *p.mesh[k];
  for (int c : m.vertex_component()) pc.excluded_vertices += c != m.vertex_component()[pc.source.vertex];
  if (k == p.R) {
    for (const auto& e : fields.constraints) pc.extremity_vertices.push_back(e.vertex);
  } else if (p.shares_connectivity[k]) {
    for (const auto& e : fields.constraints) {
      pc.extremity_vertices.push_back(e.vertex);
      pc.match.distance.push_back(p.geo[k].geodesic->distance({e.vertex}));
    }
    pc.match.from_source = p.geo[k].geodesic->distance({pc.source.vertex});
  } else {
    match_pose(p, k, fields, mapper, remapper, options, pc);
  }
}

void report_constraints(const std::vector<PoseConstraints>& poses, const ExtractOptions& options,
                        const Reporter& reporter) {
  for (int k = 0; k < static_cast<int>(poses.size()); ++k) {
    const PoseConstraints& pc = poses[k];
    if (pc.remapped_from >= 0)
      reporter.warn(pose_name(k) + ": the extremities did not match from the mapped source (vertex " +
                    std::to_string(pc.remapped_from) + "); mapped again from the tips of " +
                    std::to_string(options.source.map.retry_samples) + " samples, they match from vertex " +
                    std::to_string(pc.source.vertex) + " (largest mismatch " +
                    std::to_string(pc.extremity_mismatch) + "); check it, or give it with --pose-sources");
    if (pc.moved_from >= 0)
      reporter.warn(
          pose_name(k) + ": the mapped source (vertex " + std::to_string(pc.moved_from) +
          ") saw the mirror pairs of extremities the other way round from the reference's; moved to vertex " +
          std::to_string(pc.source.vertex) + " on the reference's side");
    if (pc.mirror_swaps > 0)
      reporter.debug(pose_name(k) + ": " + std::to_string(pc.mirror_swaps) + " mirror pair(s) swapped");
    if (pc.separated > 0)
      reporter.warn(
          pose_name(k) + ": " + std::to_string(pc.separated) +
          " extremity(ies) matched to a limb another one had taken were moved to another candidate; if "
          "the skeleton looks wrong there, check this pose's source (--pose-sources)");
    if (pc.excluded_vertices > 0)
      reporter.warn(pose_name(k) + ": " + std::to_string(pc.excluded_vertices) +
                    " vertices on other components (small shells) are left out of the skeleton");
  }
}

}  // namespace

const Eigen::VectorXd& HarmonicFields::extremity_distance(int k, int e) const {
  return k == reference_pose ? reference.distance[e] : pose[k].match.distance[e];
}

const Eigen::VectorXd& HarmonicFields::source_distance(int k) const {
  return k == reference_pose ? reference.from_source : pose[k].match.from_source;
}

void HarmonicFields::release_distances() {
  for (auto& pc : pose) pc.match.distance.clear(), pc.match.from_source.resize(0);
}

HarmonicFields harmonic_fields(const PipelinePoses& p, const PoseSources& sources,
                               const ExtractOptions& options, const Reporter& reporter) {
  HarmonicFields out;
  out.reference_pose = p.R;
  reference_constraints(p, sources.reference_source, options, out, reporter);
  out.pose.resize(p.N);
  out.f.resize(p.N);
  // One mapper for every pose that is mapped again, whose reference side is computed on first use only.
  MapSourceOptions remap_options = options.source.map;
  remap_options.farthest_samples = remap_options.retry_samples;
  const SourceMapper remapper(p.geo[p.R], sources.reference_source, remap_options);
  parallel_for(p.N, options.threads, [&](int k) {
    PoseConstraints& pc = out.pose[k];
    pc.source = sources.pose[k];
    constrain_pose(p, k, out, sources.mapper, remapper, options, pc);
    std::vector<Extremity> cons = out.constraints;
    for (size_t i = 0; i < cons.size(); ++i) cons[i].vertex = pc.extremity_vertices[i];
    out.f[k] = harmonic_function(*p.mesh[k], p.geo[k].ops.L, pc.source.vertex, cons,
                                 options.constraints.harmonic, &p.geo[k].ops.elimination_order);
  });
  report_constraints(out.pose, options, reporter);
  return out;
}

}  // namespace hskel
