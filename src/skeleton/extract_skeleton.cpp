#include "hskel/skeleton/extract_skeleton.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <set>
#include <thread>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "hskel/core/error.h"
#include "hskel/core/parallel_for.h"
#include "hskel/geometry/heat_smooth.h"
#include "hskel/reeb/level_sets.h"
#include "hskel/reeb/resample_isocurve.h"
#include "hskel/skeleton/correct_source_side.h"
#include "hskel/skeleton/drop_rigid_joints.h"
#include "hskel/skeleton/end_margins.h"
#include "hskel/skeleton/group_mirror_twins.h"
#include "hskel/skeleton/limb_sections.h"
#include "hskel/skeleton/match_extremities.h"
#include "hskel/skeleton/place_at_kinks.h"
#include "hskel/skeleton/plateau_centres.h"
#include "hskel/skeleton/pose_geometry.h"
#include "hskel/skeleton/skeleton_tree.h"
#include "hskel/skeleton/worst_exiting_bone.h"

namespace hskel {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string pose_name(int k) { return "pose " + std::to_string(k); }

// One corresponding isocurve along a canonical branch, in every pose: an isocurve of f (a Reeb node) or a limb
// section (limb_sections.h).
struct Correspondence {
  int uniform_index = -1;              // the reference curve's uniform level; for limb sections, an index
                                       // increasing towards the tip shared by mirror twins
  double value = 0.0;                  // f on the reference's curve (its isovalue, or its mean along a section)
  std::vector<const Isocurve*> curve;  // per pose
};

const Isocurve& curve_of(const ReebGraph& g, int node) {
  const ReebNode& n = g.nodes[node];
  return g.levels[n.level].curves[n.curve];
}

// Indices of limb sections: kLimbSectionIndex - j for the section j steps from the tip, so that they increase
// towards the tip like uniform levels and mirror twins share them.
constexpr int kLimbSectionIndex = 1 << 20;
// At most this many joints per branch are added where its bones leave the limb (ExtractOptions::bone_exit_radii).
constexpr int kMaxBoneSplits = 4;

double mean_H(const Isocurve& c) { return c.length > 0.0 ? c.integral_H / c.length : 0.0; }

Eigen::Vector3d node_position(const ReebGraph& g, int node) {
  const ReebNode& n = g.nodes[node];
  return n.kind == ReebNodeKind::isocurve ? curve_of(g, node).center : n.position;
}

// Interior isocurve nodes of a branch that lie on uniform levels: uniform index -> node.
std::map<int, int> uniform_nodes(const ReebGraph& g, const SkeletonBranch& b) {
  std::map<int, int> out;
  for (size_t i = 1; i + 1 < b.nodes.size(); ++i) {
    const ReebNode& n = g.nodes[b.nodes[i]];
    if (n.kind != ReebNodeKind::isocurve) continue;
    const int u = g.levels[n.level].uniform_index;
    if (u >= 0) out[u] = b.nodes[i];
  }
  return out;
}

// Local maxima of the smoothed score (SPEC "Joints from D(i)") along arc length s: outside the margins,
// above the threshold, the largest within +-suppression.
std::vector<int> local_maxima(const std::vector<double>& S, const std::vector<double>& s,
                              const std::vector<bool>& allowed, double suppression, double threshold) {
  std::vector<int> out;
  const int T = static_cast<int>(S.size());
  for (int t = 0; t < T; ++t) {
    if (!allowed[t] || !(S[t] >= threshold) || S[t] <= 0.0) continue;
    bool is_max = true;
    for (int u = 0; u < T && is_max; ++u)
      if (allowed[u] && std::abs(s[u] - s[t]) <= suppression && (S[u] > S[t] || (S[u] == S[t] && u < t)))
        is_max = false;
    if (is_max) out.push_back(t);
  }
  return out;
}

// Gaussian smoothing of D over arc length (sigma <= 0: unchanged).
std::vector<double> smooth(const std::vector<double>& D, const std::vector<double>& s, double sigma) {
  if (!(sigma > 0.0)) return D;
  std::vector<double> out(D.size(), 0.0);
  for (size_t t = 0; t < D.size(); ++t) {
    double sum = 0.0, w = 0.0;
    for (size_t u = 0; u < D.size(); ++u) {
      const double x = (s[u] - s[t]) / sigma;
      if (std::abs(x) > 3.0) continue;
      const double g = std::exp(-0.5 * x * x);
      sum += g * D[u], w += g;
    }
    out[t] = sum / w;
  }
  return out;
}

// A joint under construction: its position along its branch and per pose.
struct JointSpec {
  JointKind kind = JointKind::joint;
  int branch = -1;
  int t = -1;               // index into the branch's correspondences (-1: none, e.g. a junction)
  int parent = -1;          // index into the spec list
  double isovalue = 0.0;
  std::vector<Eigen::Vector3d> position;  // per pose
  bool removed = false;
  int group = -1;            // joints placed together on symmetric branches share a group
  bool branch_root = false;  // the first joint of a branch leaving a junction
};

// A line through the centres of an isocurve stretch: a point and a unit direction (principal axis).
struct Axis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::UnitX();
  bool valid = false;
  double radius = 0.0;  // mean local radius (length / 2 pi) of the isocurves it was fit to
};

Axis fit_axis(const std::vector<Eigen::Vector3d>& pts) {
  Axis a;
  if (pts.size() < 2) return a;
  for (const auto& p : pts) a.point += p / static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - a.point) * (p - a.point).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  a.direction = es.eigenvectors().col(2);
  a.valid = es.eigenvalues()(2) > 0.0;
  return a;
}

// The point nearest (least squares) to the given axes, pulled slightly towards `prior` so that nearly
// parallel axes (a spine going straight through a junction) stay well posed.
Eigen::Vector3d meeting_point(const std::vector<Axis>& axes, const Eigen::Vector3d& prior, double prior_weight) {
  Eigen::Matrix3d A = prior_weight * Eigen::Matrix3d::Identity();
  Eigen::Vector3d b = prior_weight * prior;
  for (const auto& ax : axes) {
    if (!ax.valid) continue;
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - ax.direction * ax.direction.transpose();
    A += P;
    b += P * ax.point;
  }
  return A.ldlt().solve(b);
}

}  // namespace

const char* to_string(JointKind kind) {
  switch (kind) {
    case JointKind::root: return "root";
    case JointKind::junction: return "junction";
    case JointKind::joint: return "joint";
    case JointKind::tip: return "tip";
  }
  return "unknown";
}

ExtractResult extract_skeleton(const std::vector<const Mesh*>& poses, int source_vertex, const ExtractOptions& options,
                               const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("extract options: " + why);
  const int N = static_cast<int>(poses.size());
  if (N < 2) throw InvalidInput("skeleton extraction needs at least 2 poses, got " + std::to_string(N));
  const int R = options.reference;
  if (R >= N) throw InvalidInput("reference pose " + std::to_string(R) + " does not exist (" + std::to_string(N) +
                                 " poses)");
  for (int k = 0; k < N; ++k)
    if (!poses[k]) throw InvalidInput(pose_name(k) + " is null");
  const Mesh& ref_mesh = *poses[R];
  if (source_vertex < -1 || source_vertex >= ref_mesh.num_vertices())
    throw InvalidInput("source vertex " + std::to_string(source_vertex) + " is out of range for the reference (" +
                       std::to_string(ref_mesh.num_vertices()) + " vertices; -1 chooses one automatically)");
  const auto t_total = Clock::now();
  ExtractResult res;
  res.poses.resize(N);

  // Operators and factorisations, once per pose.
  auto t0 = Clock::now();
  std::vector<PoseGeometry> geo(N);
  std::vector<bool> shares_connectivity(N, false);
  for (int k = 0; k < N; ++k) shares_connectivity[k] = k != R && same_connectivity(ref_mesh, *poses[k]);
  parallel_for(N, options.threads, [&](int k) { geo[k] = pose_geometry(*poses[k], options.constraints.harmonic.geodesic); });
  reporter.progress("operators", 1.0);
  res.timings.harmonic += seconds_since(t0);

  // 1. Source on every pose (chosen on the reference first when not given).
  t0 = Clock::now();
  if (!options.source.pose_sources.empty() && static_cast<int>(options.source.pose_sources.size()) != N)
    throw InvalidInput("pose_sources needs one entry per pose (" + std::to_string(N) + "), got " +
                       std::to_string(options.source.pose_sources.size()));
  for (int k = 0; k < static_cast<int>(options.source.pose_sources.size()); ++k) {
    const int v = options.source.pose_sources[k];
    if (v < -1 || v >= poses[k]->num_vertices())
      throw InvalidInput(pose_name(k) + ": explicit source vertex " + std::to_string(v) + " is out of range");
  }
  // The reference's entry of pose_sources is its source when none is given otherwise.
  if (!options.source.pose_sources.empty() && options.source.pose_sources[R] >= 0) {
    if (source_vertex >= 0 && source_vertex != options.source.pose_sources[R])
      throw InvalidInput("the reference pose's source is given twice: vertex " + std::to_string(source_vertex) +
                         " and, in pose_sources, vertex " + std::to_string(options.source.pose_sources[R]));
    source_vertex = options.source.pose_sources[R];
  }
  if (source_vertex < 0) {
    const AutoSource a = choose_source(geo[R], options.source.map);
    source_vertex = a.vertex;
    res.source_choice = a.reason;
    reporter.info("no source given: chose vertex " + std::to_string(a.vertex) + ": " + a.reason);
  }
  if (ref_mesh.vertex_component()[source_vertex] != geo[R].component)
    reporter.warn("the source vertex is not on the reference's largest component");

  const SourceMapper mapper(geo[R], source_vertex, options.source.map);
  parallel_for(N, options.threads, [&](int k) {
    PoseReport& pr = res.poses[k];
    if (k != R && !options.source.pose_sources.empty() && options.source.pose_sources[k] >= 0) {
      pr.source_vertex = options.source.pose_sources[k];
      pr.source_method = SourceMethod::given;
      return;
    }
    if (k == R) {
      pr.source_vertex = source_vertex;
      pr.source_method = res.source_choice.empty() ? SourceMethod::given : SourceMethod::automatic;
      return;
    }
    const SourceMatch m = mapper.map(geo[k]);
    pr.source_vertex = m.vertex;
    pr.source_method = m.method;
    pr.source_error = m.descriptor_error;
  });
  reporter.progress("map source", 1.0);
  res.timings.map_source = seconds_since(t0);

  // 2-3. The reference's constraints, matched on every pose; harmonic function per pose.
  t0 = Clock::now();
  {
    const Eigen::VectorXd p = poisson_field(ref_mesh, geo[R].ops, source_vertex, options.constraints.harmonic);
    res.constraints = find_extremities(ref_mesh, geo[R].ops, p, source_vertex,
                                       geo[R].geodesic->distance({source_vertex}), options.constraints.harmonic);
  }
  if (res.constraints.empty()) throw InvalidInput("the reference pose has no extremity");
  // The extremities' distance fields on the reference: the twin grouping's descriptors, then the matching's.
  std::vector<Eigen::VectorXd> extremity_fields;
  if (options.constraints.twin_groups) {
    std::vector<Eigen::VectorXd> descriptors;
    for (const auto& e : res.constraints) {
      extremity_fields.push_back(geo[R].geodesic->distance({e.vertex}));
      descriptors.push_back(distance_quantiles(geo[R], extremity_fields.back(), options.source.map.quantiles));
    }
    group_mirror_twins(res.constraints, descriptors, options.constraints.mirror_tolerance, options.constraints.twin_distance_tolerance);
  }
  {
    int groups = 0;
    for (const auto& e : res.constraints) groups = std::max(groups, e.symmetry_group + 1);
    reporter.info("reference: " + std::to_string(res.constraints.size()) + " extremities in " +
                  std::to_string(groups) + " symmetry groups");
  }
  // The reference side of the extremity matching (distances and descriptors from each extremity), once; also
  // used below to tell mirror twins.
  const ReferenceExtremities ref_ext =
      reference_extremities(geo[R], source_vertex, res.constraints, options.source.map.quantiles,
                            options.constraints.mirror_tolerance, std::move(extremity_fields));
  // The matching's distance fields are kept for the limb sections (stage 5b). A pose sharing the reference's
  // connectivity takes its source and extremities by index (vertex i is the same point) but its distances from
  // its own surface, as a pose of its own triangulation does: the fast path must give the general path's answer.
  // (The reference's distances on every pose cut each limb at the same material rings, while the general path
  // cuts it at the same distances; over remeshing seeds 1-3, that difference alone put the joints from the poses
  // as given 0.0110 of the diagonal from those from their remeshings, 0.0099 with their own distances: horse
  // gallop 0.0089 -> 0.0055, crane 0.0079 -> 0.0055, samba 0.0127 -> 0.0090; cow 0.0122 -> 0.0133.)
  std::vector<ExtremityMatch> matched(N);
  auto extremity_distance = [&](int k, int e) -> const Eigen::VectorXd& {
    return k == R ? ref_ext.distance[e] : matched[k].distance[e];
  };
  auto source_distance = [&](int k) -> const Eigen::VectorXd& {
    return k == R ? ref_ext.from_source : matched[k].from_source;
  };
  res.f.resize(N);
  std::vector<int> swaps(N, 0), separated(N, 0), moved_source(N, -1), rematched_source(N, -1);
  // The second mapping below, for a pose whose extremities do not match from its mapped source: one mapper for
  // every such pose, whose reference side is computed on first use only.
  MapSourceOptions remap_options = options.source.map;
  remap_options.farthest_samples = remap_options.retry_samples;
  const SourceMapper remapper(geo[R], source_vertex, remap_options);
  parallel_for(N, options.threads, [&](int k) {
    PoseReport& pr = res.poses[k];
    const Mesh& m = *poses[k];
    for (int c : m.vertex_component()) pr.excluded_vertices += c != m.vertex_component()[pr.source_vertex];
    if (k == R) {
      for (const auto& e : res.constraints) pr.extremity_vertices.push_back(e.vertex);
    } else if (shares_connectivity[k]) {
      for (const auto& e : res.constraints) {
        pr.extremity_vertices.push_back(e.vertex);
        matched[k].distance.push_back(geo[k].geodesic->distance({e.vertex}));
      }
      matched[k].from_source = geo[k].geodesic->distance({pr.source_vertex});
    } else {
      try {
        matched[k] = match_extremities(ref_ext, geo[k], pr.source_vertex, options.constraints.harmonic,
                                       options.constraints.max_extremity_mismatch, pose_name(k), options.source.map.quantiles);
      } catch (const InvalidInput& failure) {
        // The matching also tests a mapped source: from a source in the wrong place no extremity's distance fits.
        // The source is then mapped again from tips found with retry_samples farthest-point samples (as
        // choose_source retries), and kept if the extremities match from it. Measured on the benchmark's seed 4
        // with --edge-jitter 0.3: horse-16's pose 7 (15k faces against the reference's 40k) had its source mapped
        // 0.10 of the diagonal below its nose (descriptor error 0.187), and an extremity's best mismatch was 0.73;
        // mapped again, the source is 0.013 from the nose (error 0.082, largest mismatch 0.26). Each pose tip
        // as the source, refined by shape, was tried too: the extremities matched from every one of six tips
        // (largest mismatch 0.19-0.41), the tail's and a hoof's best, so the matching alone cannot choose a source.
        if (pr.source_method != SourceMethod::descriptor || !options.source.retry) throw;
        const SourceMatch remapped = remapper.map(geo[k]);
        try {
          matched[k] = match_extremities(ref_ext, geo[k], remapped.vertex, options.constraints.harmonic,
                                         options.constraints.max_extremity_mismatch, pose_name(k), options.source.map.quantiles);
        } catch (const InvalidInput&) {
          throw InvalidInput(std::string(failure.what()) + "; its source (vertex " + std::to_string(pr.source_vertex) +
                             ", mapped with descriptor error " + std::to_string(pr.source_error) +
                             ") may be off, and mapped again (vertex " + std::to_string(remapped.vertex) +
                             ") the extremities did not match either: give this pose's source with --pose-sources");
        }
        rematched_source[k] = pr.source_vertex;
        pr.source_vertex = remapped.vertex;
        pr.source_error = remapped.descriptor_error;
      }
      if (pr.source_method == SourceMethod::descriptor) {
        // The mapped source may sit at its twin place on the symmetry plane (the back of a round head): its reading
        // of the matched mirror pairs tells (correct_source_side.h).
        const SourceSide side = correct_source_side(ref_ext, geo[k], pr.source_vertex, matched[k], [&](int v) {
          return mapper.refine(geo[k], v).vertex;
        });
        if (side.moved) {
          moved_source[k] = pr.source_vertex;
          pr.source_vertex = side.vertex;
          pr.source_method = SourceMethod::descriptor_other_side;
          matched[k] = match_extremities(ref_ext, geo[k], pr.source_vertex, options.constraints.harmonic,
                                         options.constraints.max_extremity_mismatch, pose_name(k), options.source.map.quantiles);
        }
        if (rematched_source[k] >= 0 && !side.moved) pr.source_method = SourceMethod::descriptor_mapped_again;
      }
      pr.extremity_vertices = matched[k].vertices;
      pr.extremity_mismatch = matched[k].max_mismatch;
      swaps[k] = matched[k].mirror_swaps;
      separated[k] = matched[k].separated;
    }
    std::vector<Extremity> cons = res.constraints;
    for (size_t i = 0; i < cons.size(); ++i) cons[i].vertex = pr.extremity_vertices[i];
    res.f[k] = harmonic_function(m, geo[k].ops.L, pr.source_vertex, cons, options.constraints.harmonic,
                                 &geo[k].ops.elimination_order);
  });
  for (int k = 0; k < N; ++k) {
    if (rematched_source[k] >= 0)
      reporter.warn(pose_name(k) + ": the extremities did not match from the mapped source (vertex " +
                    std::to_string(rematched_source[k]) + "); mapped again from the tips of " +
                    std::to_string(options.source.map.retry_samples) + " samples, they match from vertex " +
                    std::to_string(res.poses[k].source_vertex) + " (largest mismatch " +
                    std::to_string(res.poses[k].extremity_mismatch) + "); check it, or give it with --pose-sources");
    if (moved_source[k] >= 0)
      reporter.warn(pose_name(k) + ": the mapped source (vertex " + std::to_string(moved_source[k]) +
                    ") saw the mirror pairs of extremities the other way round from the reference's; moved to vertex " +
                    std::to_string(res.poses[k].source_vertex) + " on the reference's side");
    if (swaps[k] > 0) reporter.debug(pose_name(k) + ": " + std::to_string(swaps[k]) + " mirror pair(s) swapped");
    if (separated[k] > 0)
      reporter.warn(pose_name(k) + ": " + std::to_string(separated[k]) +
                    " extremity(ies) matched to a limb another one had taken were moved to another candidate; if "
                    "the skeleton looks wrong there, check this pose's source (--pose-sources)");
    if (res.poses[k].excluded_vertices > 0)
      reporter.warn(pose_name(k) + ": " + std::to_string(res.poses[k].excluded_vertices) +
                    " vertices on other components (small shells) are left out of the skeleton");
  }
  reporter.progress("harmonic", 1.0);
  res.timings.harmonic += seconds_since(t0);

  // 4. Reeb graphs, trees, topological filter.
  t0 = Clock::now();
  // The mean curvature that D compares (∫H dl over each isocurve), smoothed at curvature_smoothing x sqrt(area).
  std::vector<Eigen::VectorXd> smoothed_H(N);
  parallel_for(N, options.threads, [&](int k) {
    const double scale = options.score.curvature_smoothing * std::sqrt(geo[k].area);
    smoothed_H[k] = heat_smooth(geo[k].ops.L, geo[k].ops.vertex_area, geo[k].ops.mean_curvature, scale * scale,
                                &geo[k].ops.elimination_order);
  });
  res.reeb.resize(N);
  std::vector<SkeletonTree> trees(N);
  parallel_for(N, options.threads, [&](int k) {
    res.reeb[k] = reeb_graph(*poses[k], res.f[k], smoothed_H[k], geo[k].ops.gaussian_curvature,
                             options.reeb);
    const ReebGraph& g = res.reeb[k];
    res.poses[k].reeb_nodes = static_cast<int>(g.nodes.size());
    res.poses[k].reeb_key_nodes = static_cast<int>(g.key_nodes.size());
    res.poses[k].reeb_loops = g.num_loops;
    try {
      trees[k] = skeleton_tree(g, res.poses[k].source_vertex, res.poses[k].extremity_vertices);
    } catch (const InvalidInput& e) {
      throw InvalidInput(pose_name(k) + ": " + e.what());
    }
  });
  for (int k = 0; k < N; ++k)
    if (trees[k].dropped_loops > 0)
      reporter.warn(pose_name(k) + ": the Reeb graph has " + std::to_string(trees[k].dropped_loops) +
                    " loop(s) (a handle, genus > 0); the branch closing each loop is left out of the skeleton");
  reporter.progress("reeb graph", 1.0);
  const std::vector<std::vector<int>> keep = consensus_leaf_sets(trees);
  if (keep.empty() || keep.front().size() != res.constraints.size())
    throw SolverFailure("the poses' Reeb graphs share no common branch structure");
  for (int k = 0; k < N; ++k) {
    res.poses[k].contracted_branches = static_cast<int>(trees[k].branches.size() - keep.size());
    trees[k] = filter_tree(trees[k], keep);
  }
  res.branches = keep;
  for (const auto& b : trees[R].branches) res.branch_parent.push_back(b.parent);
  res.timings.reeb = seconds_since(t0);

  // 5. Isocurve correspondence along every canonical branch.
  t0 = Clock::now();
  const int NB = static_cast<int>(keep.size());
  std::vector<std::vector<Correspondence>> corr(NB);
  for (int b = 0; b < NB; ++b) {
    std::vector<std::map<int, int>> un(N);
    for (int k = 0; k < N; ++k) un[k] = uniform_nodes(res.reeb[k], trees[k].branches[b]);
    for (const auto& [u, node0] : un[R]) {
      Correspondence c;
      c.uniform_index = u;
      c.value = res.reeb[R].nodes[node0].value;
      c.curve.assign(N, nullptr);
      c.curve[R] = &curve_of(res.reeb[R], node0);
      const double K0 = curve_of(res.reeb[R], node0).integral_K;
      bool complete = true;
      for (int k = 0; k < N && complete; ++k) {
        if (k == R) continue;
        double best = std::numeric_limits<double>::infinity();
        for (int w = -options.correspondence.curvature_window; w <= options.correspondence.curvature_window; ++w) {
          auto it = un[k].find(u + w);
          if (it == un[k].end()) continue;
          // Prefer the same level; move only when ∫K dl matches clearly better.
          const double d = std::abs(curve_of(res.reeb[k], it->second).integral_K - K0) * (1.0 + 0.1 * std::abs(w));
          if (d < best) best = d, c.curve[k] = &curve_of(res.reeb[k], it->second);
        }
        complete = c.curve[k] != nullptr;
      }
      if (complete) corr[b].push_back(std::move(c));
    }
  }

  // Symmetric leaf branches share their joints (stage 6) and their split saddle when one has none (5b): their
  // extremities share a symmetry group (a twin pair, or with distance groups an equal geodesic distance to the
  // source) AND are mirror twins, with near-equal geodesic-distance descriptors on the reference. The distance to
  // the source alone groups a horse's tail with its hind legs (2.17 vs 2.15-2.16), and legs' joints copied onto
  // the tail (and back) were most of the extra joints on remeshed poses.
  std::vector<int> sym_class(NB, -1);
  {
    std::map<int, std::vector<int>> by_group;
    for (int b = 0; b < NB; ++b)
      if (keep[b].size() == 1) by_group[res.constraints[keep[b][0]].symmetry_group].push_back(b);
    int c = 0;
    for (const auto& [g, members] : by_group) {
      std::vector<int> firsts;  // first member of each class of this group
      for (int b : members) {
        int cls = -1;
        for (int f : firsts) {
          const Eigen::VectorXd& a = ref_ext.descriptor[keep[b][0]];
          const Eigen::VectorXd& d = ref_ext.descriptor[keep[f][0]];
          const double err = (a - d).norm() / std::max(d.norm(), 1e-300);
          reporter.debug("mirror test: branches " + std::to_string(b) + " and " + std::to_string(f) +
                         ": descriptor difference " + std::to_string(err));
          if (cls < 0 && err < options.constraints.mirror_tolerance) cls = sym_class[f];
        }
        if (cls < 0) cls = c++, firsts.push_back(b);
        sym_class[b] = cls;
      }
    }
  }

  // 5b. Leaf branches: limb sections (limb_sections.h) replace the isocurves of f, from the farthest point from
  // the tip of the limb's loop of f just past its split saddle (where the limb meets the body) to the tip's cap
  // (the first section pi/2 local radii from the tip: a hemispherical cap's rim, around the centre of the
  // tip's sphere, where a bone ends), at the same distances in every pose. The root joint goes to the centre of
  // the source's cap likewise.
  std::vector<std::vector<std::vector<Isocurve>>> sections(NB);  // [branch][pose][j]; corr points into it
  std::vector<bool> limb(NB, false);                               // the branch uses limb sections
  std::vector<Eigen::Vector3d> source_cap;                         // per pose, or empty
  if (options.correspondence.limb_sections) {
    const double step = options.correspondence.limb_section_step * std::sqrt(geo[R].area);
    std::vector<int> limbs;
    for (int b = 0; b < NB; ++b)
      if (keep[b].size() == 1 && trees[R].branches[b].parent >= 0) limbs.push_back(b);
    for (int b : limbs) sections[b].resize(N);
    // A limb whose branch of f is too short to hold an isocurve common to every pose (a short arm splitting off
    // near its hand) borrows its split saddle's distance from a mirror twin: twins' sections share distances.
    // The distance is the largest from the tip on the limb's loop of f limb_saddle_offset level spacings past the
    // split saddle's value (ExtractOptions::limb_saddle_offset), or on its first corresponding isocurve.
    auto saddle_distance = [&](int k, int b) {
      int from = corr[b].empty() ? -1 : b;
      for (int c = 0; c < NB && from < 0; ++c)
        if (c != b && sym_class[b] >= 0 && sym_class[c] == sym_class[b] && !corr[c].empty()) from = c;
      if (from < 0) return std::numeric_limits<double>::quiet_NaN();
      const Eigen::VectorXd& d = extremity_distance(k, keep[from][0]);
      const Isocurve& first = *corr[from][0].curve[k];
      if (options.correspondence.limb_saddle_offset > 0.0) {
        const ReebGraph& g = res.reeb[k];
        const double value = g.nodes[trees[k].branches[from].nodes.front()].value +
                             options.correspondence.limb_saddle_offset * (g.max_value - g.min_value) / options.reeb.num_levels;
        const std::vector<Isocurve> loops = level_set(*poses[k], res.f[k], value);
        const Isocurve* loop = nullptr;  // the limb's: nearest its first isocurve
        for (const Isocurve& c : loops)
          if (!loop || (c.center - first.center).squaredNorm() < (loop->center - first.center).squaredNorm()) loop = &c;
        if (loop) return field_on_curve(*poses[k], d, *loop).max;
      }
      return field_on_curve(*poses[k], d, first).max;
    };
    // The split saddle's distance from the tip is intrinsic, so the same in every pose up to noise; the median
    // over the poses, because one pose's first isocurve of f can sit far nearer the tip (measured: a remeshed
    // wolf's leg, 1.87 against 2.51-2.80 in the other six poses), and the sections' count is the poses' minimum.
    std::vector<double> saddle_of(NB, std::numeric_limits<double>::quiet_NaN());
    for (int b : limbs) {
      std::vector<double> all;
      for (int k = 0; k < N; ++k) {
        const double v = saddle_distance(k, b);
        if (std::isfinite(v)) all.push_back(v);
      }
      if (all.empty()) continue;
      std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
      saddle_of[b] = all[all.size() / 2];
    }
    // Past the saddle while the limb stays a limb: sections within limb_growth of the radius there, which
    // limb_section_ends takes from every pose. The sections' lengths come first (up to twice the saddle's
    // distance), then the sections themselves up to each pose's end: holding every pose's sections that far
    // raised horse-16's peak memory from 222 to 273 MB.
    std::vector<std::vector<Isocurve>> source_sections(N);
    std::vector<int> at_saddle(NB, 0);
    for (int b : limbs)
      at_saddle[b] = std::isfinite(saddle_of[b]) ? static_cast<int>(std::floor(saddle_of[b] / step)) : 0;
    std::vector<std::vector<std::vector<double>>> lengths(NB, std::vector<std::vector<double>>(N));
    parallel_for(N, options.threads, [&](int k) {
      for (int b : limbs)
        for (const Isocurve& c : limb_sections(*poses[k], extremity_distance(k, keep[b][0]), step, 2 * at_saddle[b]))
          lengths[b][k].push_back(c.length);
      // A cap is about a local radius deep; 0.1 sqrt(area) bounds the search.
      source_sections[k] = limb_sections(*poses[k], source_distance(k), step,
                                         static_cast<int>(0.1 / options.correspondence.limb_section_step));
    });
    std::vector<std::vector<int>> ends(NB);
    for (int b : limbs) ends[b] = limb_section_ends(lengths[b], std::vector<int>(N, at_saddle[b]), options.correspondence.limb_growth);
    lengths.clear();
    parallel_for(N, options.threads, [&](int k) {
      for (int b : limbs)
        sections[b][k] = limb_sections(*poses[k], extremity_distance(k, keep[b][0]), step, ends[b][k],
                                       smoothed_H[k], geo[k].ops.gaussian_curvature);
    });
    for (int b : limbs) {
      size_t count = sections[b][R].size();
      for (int k = 0; k < N; ++k) count = std::min(count, sections[b][k].size());
      const int cap = std::min(static_cast<int>(count), cap_section(sections[b][R], step));
      if (static_cast<int>(count) - cap < 3) {
        reporter.debug("branch " + std::to_string(b) + ": too short for limb sections, isocurves of f kept");
        continue;
      }
      std::vector<Correspondence> cs;
      for (int j = static_cast<int>(count) - 1; j >= cap; --j) {
        Correspondence c;
        c.uniform_index = kLimbSectionIndex - j;
        c.value = field_on_curve(ref_mesh, res.f[R], sections[b][R][j]).mean;
        for (int k = 0; k < N; ++k) c.curve.push_back(&sections[b][k][j]);
        cs.push_back(std::move(c));
      }
      reporter.debug("branch " + std::to_string(b) + ": " + std::to_string(cs.size()) +
                     " limb sections replace " + std::to_string(corr[b].size()) + " isocurves of f");
      corr[b] = std::move(cs);
      limb[b] = true;
    }
    const int cap = cap_section(source_sections[R], step);
    bool ok = cap < static_cast<int>(source_sections[R].size());
    for (int k = 0; k < N && ok; ++k) ok = source_sections[k][cap].length > 0.0;
    if (ok)
      for (int k = 0; k < N; ++k) source_cap.push_back(source_sections[k][cap].center);
  }
  matched.clear();  // the distance fields are no longer needed

  // 6. D(i) per branch, shared by symmetric branches, local maxima -> joints.
  const double unit = std::sqrt(geo[R].area);
  std::vector<std::vector<double>> Dsm(NB), Asm(NB), arc(NB), score(NB);
  std::vector<std::vector<double>> margin(NB);  // the end margins' weight of the score, in [0, 1]; 0: no joint
  double Dmax = 0.0;
  for (int b = 0; b < NB; ++b) {
    const int T = static_cast<int>(corr[b].size());
    std::vector<double> D(T, 0.0), A(T, 0.0), radius(T, 0.0);
    arc[b].assign(T, 0.0);
    for (int t = 0; t < T; ++t) {
      const Isocurve& c0 = *corr[b][t].curve[R];
      radius[t] = c0.length / (2.0 * M_PI) / unit;
      if (t > 0)
        arc[b][t] = arc[b][t - 1] + (c0.center - corr[b][t - 1].curve[R]->center).norm() / unit;
      const double h0 = mean_H(c0);
      std::vector<double> change;
      for (int k = 0; k < N; ++k)
        if (k != R) change.push_back(std::abs(mean_H(*corr[b][t].curve[k]) - h0));
      if (change.empty()) continue;
      if (options.score.curvature_change == CurvatureChange::mean) {
        D[t] = std::accumulate(change.begin(), change.end(), 0.0) / static_cast<double>(change.size());
      } else {
        std::sort(change.rbegin(), change.rend());
        D[t] = change[std::min(options.score.curvature_outlier_poses, std::max(0, static_cast<int>(change.size()) - 2))];
      }
    }
    // Articulation change at t: windows of articulation_window local radii before and after t; on a limb, the
    // window after t (towards the tip) may be as short as articulation_tip_window of that.
    auto centre = [&](int k, int u) { return corr[b][u].curve[k]->center; };
    const double after_fraction = limb[b] ? options.score.articulation_tip_window : 1.0;
    for (int t = 0; t < T; ++t) {
      const double w = options.score.articulation_window * radius[t];
      int lo = t, hi = t;
      while (lo > 0 && arc[b][t] - arc[b][lo] < w) --lo;
      while (hi < T - 1 && arc[b][hi] - arc[b][t] < w) ++hi;
      if (arc[b][t] - arc[b][lo] < w || arc[b][hi] - arc[b][t] < after_fraction * w) continue;
      const Eigen::Vector3d before0 = centre(R, t) - centre(R, lo), after0 = centre(R, hi) - centre(R, t);
      for (int k = 0; k < N; ++k) {
        if (k == R) continue;
        const Eigen::Vector3d beforek = centre(k, t) - centre(k, lo), afterk = centre(k, hi) - centre(k, t);
        if (before0.norm() == 0.0 || beforek.norm() == 0.0 || after0.norm() == 0.0 || afterk.norm() == 0.0) continue;
        const Eigen::Vector3d aligned = Eigen::Quaterniond::FromTwoVectors(before0, beforek) * after0;
        const double c = aligned.normalized().dot(afterk.normalized());
        A[t] = std::max(A[t], std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
      }
    }
    Dsm[b] = smooth(D, arc[b], options.score.smoothing);
    Asm[b] = smooth(A, arc[b], options.score.smoothing);
    for (double d : Dsm[b]) Dmax = std::max(Dmax, d);
    // Margins in local radii from each end, their edge tapered; a limb's last section is its tip.
    margin[b] = end_margins(arc[b], radius, options.score.end_margin, options.score.end_margin_taper,
                            limb[b] ? options.score.pointed_tip_ratio : 0.0);
  }
  for (int b = 0; b < NB; ++b) {
    score[b].resize(corr[b].size());
    for (size_t t = 0; t < corr[b].size(); ++t)
      score[b][t] = margin[b][t] * ((Dmax > 0.0 ? Dsm[b][t] / Dmax : 0.0) +
                                    options.score.articulation_weight * Asm[b][t] / options.score.articulation_scale_degrees);
  }
  res.branch_profile.resize(NB);
  for (int b = 0; b < NB; ++b)
    for (size_t t = 0; t < corr[b].size(); ++t)
      res.branch_profile[b].push_back({corr[b][t].value, arc[b][t], Dsm[b][t], Asm[b][t],
                                       score[b][t], corr[b][t].curve[R]->center});
  std::vector<bool> is_leaf(NB, true);  // no branch leaves its far end
  for (int b = 0; b < NB; ++b)
    if (trees[R].branches[b].parent >= 0) is_leaf[trees[R].branches[b].parent] = false;
  std::vector<std::vector<int>> candidates(NB);  // uniform indices of joints per branch
  std::set<int> done_class;
  for (int b = 0; b < NB; ++b) {
    std::vector<int> members{b};
    if (sym_class[b] >= 0) {
      if (done_class.count(sym_class[b])) continue;
      done_class.insert(sym_class[b]);
      members.clear();
      for (int c = 0; c < NB; ++c)
        if (sym_class[c] == sym_class[b]) members.push_back(c);
    }
    // Combined score over the members at the uniform indices they all have; arc length of the first member.
    std::map<int, double> combined, arc_of;
    std::map<int, int> count, ok;
    std::vector<std::map<int, int>> t_of(members.size());  // per member, uniform index -> its isocurve
    for (size_t i = 0; i < members.size(); ++i)
      for (size_t t = 0; t < corr[members[i]].size(); ++t) {
        const int m = members[i], u = corr[m][t].uniform_index;
        t_of[i][u] = static_cast<int>(t);
        combined[u] = std::max(combined[u], score[m][t]);
        if (m == members[0]) arc_of[u] = arc[m][t];
        ++count[u];
        ok[u] += margin[m][t] > 0.0;
      }
    std::vector<int> us;
    std::vector<double> seq, sv;
    std::vector<bool> al;
    for (const auto& [u, d] : combined)
      if (count[u] == static_cast<int>(members.size()))
        us.push_back(u), seq.push_back(d), sv.push_back(arc_of[u]), al.push_back(ok[u] == count[u]);
    std::string found;
    std::vector<int> maxima = local_maxima(seq, sv, al, options.detection.suppression, options.detection.threshold);
    // On a branch cut by isocurves of f (a head's, a body's) each maximum moves to the centre of its plateau
    // (plateau_centres.h): a neck's broad bump peaks at another place on each triangulation.
    if (!limb[b] && options.placement.plateau_fraction > 0.0 && !maxima.empty()) {
      const std::vector<int> centres = plateau_centres(maxima, seq, sv, al, options.placement.plateau_fraction);
      for (size_t i = 0; i < maxima.size(); ++i)
        if (centres[i] != maxima[i])
          reporter.debug("branch " + std::to_string(b) + ": the score's maximum at uniform level " +
                         std::to_string(us[maxima[i]]) + " moves to its plateau's centre, " +
                         std::to_string(us[centres[i]]));
      maxima = centres;
    }
    std::vector<std::vector<Eigen::Vector3d>> paths;  // per member and pose, the centres at us
    if (!maxima.empty())
      for (size_t i = 0; i < members.size(); ++i)
        for (int k = 0; k < N; ++k) {
          std::vector<Eigen::Vector3d> path;
          for (int u : us) path.push_back(corr[members[i]][t_of[i].at(u)].curve[k]->center);
          paths.push_back(std::move(path));
        }
    if ((options.placement.kink_reach > 0.0 || options.placement.chain_reach > 0.0) && !maxima.empty()) {
      maxima = place_at_kinks(maxima, sv, al, options.placement.kink_reach, options.placement.chain_reach, paths);
      // Bones that leave the limb in some pose get a joint between them, and the chain is placed again
      // (worst_exiting_bone.h): a peak hidden by a higher one's flank on one triangulation.
      if (options.placement.bone_exit_radii > 0.0) {
        std::vector<double> radius;  // of the first member's isocurves on the reference, at us
        for (int u : us) radius.push_back(corr[members[0]][t_of[0].at(u)].curve[R]->length / (2.0 * M_PI));
        for (int added = 0; added < kMaxBoneSplits; ++added) {
          const std::optional<ExitingBone> exit = worst_exiting_bone(
              maxima, radius, al, paths, N, options.placement.bone_exit_radii, options.placement.bone_exit_bend_range_degrees,
              options.placement.bone_exit_split_radii);
          if (!exit) break;
          reporter.debug("branch " + std::to_string(b) + ": the bone over uniform levels " +
                         std::to_string(us[exit->from]) + "-" + std::to_string(us[exit->to]) + " leaves the limb by " +
                         std::to_string(exit->deviation) + " radii; a joint at " + std::to_string(us[exit->split]) +
                         " (" + std::to_string(exit->split_deviation) + " radii, bend range " +
                         std::to_string(exit->bend_range) + " degrees)");
          std::vector<int> seeds = maxima;
          seeds.insert(std::upper_bound(seeds.begin(), seeds.end(), exit->split), exit->split);
          maxima = place_at_kinks(seeds, sv, al, options.placement.kink_reach, options.placement.chain_reach, paths);
        }
      }
    }
    // A limb's joints where it does not bend over the poses (drop_rigid_joints.h): a horn's.
    if (limb[b] && options.placement.rigid_bend_degrees > 0.0 && !maxima.empty()) {
      RigidJointDrop drop = drop_rigid_joints(maxima, paths, N, options.placement.rigid_bend_degrees);
      for (size_t i = 0; i < drop.dropped.size(); ++i)
        reporter.debug("branch " + std::to_string(b) + ": no joint at uniform level " +
                       std::to_string(us[drop.dropped[i]]) + ": the limb's bend there varies by " +
                       std::to_string(drop.bend_changes[i]) + " degrees over the poses, under " +
                       std::to_string(options.placement.rigid_bend_degrees));
      maxima = std::move(drop.kept);
    }
    for (int t : maxima) {
      for (int m : members) candidates[m].push_back(us[t]);
      found += " " + std::to_string(us[t]) + " (score " + std::to_string(seq[t]) + ")";
    }
    reporter.debug("branch " + std::to_string(b) + " (" + std::to_string(members.size()) +
                   " symmetric): D maxima at uniform levels" + found);
    if (options.topology.branch_root_joints && trees[R].branches[b].parent >= 0)
      for (int m : members)
        if (!corr[m].empty() && is_leaf[m])
          candidates[m].insert(candidates[m].begin(), corr[m][0].uniform_index);
  }

  // Junctions a short inner branch apart are one junction (a pelvis where the tail and the legs split off at
  // slightly different values of f): the short branch is collapsed into its parent's end. A branch below a
  // collapsed one is measured from the junction it then hangs from, through the collapsed branches, against the
  // radius there: three parts leaving a head at nearly one value of f (a cow's two horn-and-ear pairs and its body)
  // split in either order, and the order must not decide which junctions are one (measured: the cow's seed-1
  // remeshing split its head at f = 0.593 and 0.598, 8.6 apart, and its second pair's junction was 32.4 from
  // the head's; as given the pairs leave the head's junction 25.0 and 26.2 from it, on a head of radius 39.2).
  std::vector<bool> collapsed(NB, false);
  std::vector<double> branch_length(NB, 0.0);  // of the inner branches measured below
  for (int b = 0; b < NB; ++b) {
    const int p = trees[R].branches[b].parent;
    if (p < 0 || is_leaf[b]) continue;
    int from = p;  // the branch whose end b's near junction is once the collapsed branches are one junction
    double above = 0.0;
    while (collapsed[from]) above += branch_length[from], from = trees[R].branches[from].parent;
    if (corr[from].empty()) continue;
    // The branch's length along its axis (through its isocurves' centres), median over the poses: its Reeb
    // nodes are saddle vertices on the surface, which on a short belly lie close below the body's axis
    // (measured: a cow's armpit and groin saddles 42 apart on a body of radius 48, its chest and pelvis 95).
    std::vector<double> lengths(N, 0.0);
    for (int k = 0; k < N; ++k) {
      const Eigen::Vector3d* last = nullptr;
      for (int n : trees[k].branches[b].nodes) {
        if (res.reeb[k].nodes[n].kind != ReebNodeKind::isocurve) continue;
        const Eigen::Vector3d& c = curve_of(res.reeb[k], n).center;
        if (last) lengths[k] += (c - *last).norm();
        last = &c;
      }
    }
    std::nth_element(lengths.begin(), lengths.begin() + N / 2, lengths.end());
    branch_length[b] = lengths[N / 2];
    const double length = above + branch_length[b];
    const double radius = corr[from].back().curve[R]->length / (2.0 * M_PI);
    collapsed[b] = length < options.topology.junction_merge * radius;
    if (collapsed[b])
      reporter.debug("branch " + std::to_string(b) + " collapsed: its junctions are " + std::to_string(length) +
                     " apart, body radius " + std::to_string(radius));
  }
  auto effective_parent = [&](int c) {
    int p = trees[R].branches[c].parent;
    while (p >= 0 && collapsed[p]) p = trees[R].branches[p].parent;
    return p;
  };

  // Joint specs: root, then per branch (parents first) its candidates and its far end.
  std::vector<JointSpec> spec;
  auto centre_at = [&](int b, int t) {
    std::vector<Eigen::Vector3d> p(N);
    for (int k = 0; k < N; ++k) p[k] = corr[b][t].curve[k]->center;
    return p;
  };
  std::vector<int> end_joint(NB, -1);
  for (int b = 0; b < NB; ++b) {
    if (collapsed[b]) {
      end_joint[b] = end_joint[trees[R].branches[b].parent];
      continue;
    }
    // A short branch (two saddles, or a saddle and a tip, a few levels apart) may hold no isocurve common
    // to every pose: its end joints then sit on its key nodes (junction, extremity or source vertex).
    auto key_positions = [&](bool far_end) {
      std::vector<Eigen::Vector3d> p(N);
      for (int k = 0; k < N; ++k) {
        const auto& nodes = trees[k].branches[b].nodes;
        p[k] = node_position(res.reeb[k], far_end ? nodes.back() : nodes.front());
      }
      return p;
    };
    int parent;
    if (trees[R].branches[b].parent < 0) {
      JointSpec root;
      root.kind = JointKind::root;
      root.branch = b;
      root.t = 0;
      root.position = corr[b].empty() ? key_positions(false) : centre_at(b, 0);
      if (!source_cap.empty()) root.position = source_cap;
      root.isovalue = corr[b].empty() ? 0.0 : corr[b][0].value;
      spec.push_back(root);
      parent = 0;
    } else {
      parent = end_joint[trees[R].branches[b].parent];
    }
    const bool leaf = is_leaf[b];
    const int T = static_cast<int>(corr[b].size());
    std::sort(candidates[b].begin(), candidates[b].end());
    candidates[b].erase(std::unique(candidates[b].begin(), candidates[b].end()), candidates[b].end());
    for (int u : candidates[b]) {
      int t = 0;
      while (t < T && corr[b][t].uniform_index != u) ++t;
      if (t >= T || (leaf && t >= T - 1)) continue;
      JointSpec j;
      j.kind = JointKind::joint;
      j.branch = b;
      j.t = t;
      j.parent = parent;
      j.position = centre_at(b, t);
      j.isovalue = corr[b][t].value;
      j.group = sym_class[b] >= 0 ? sym_class[b] * (4 * kLimbSectionIndex) + u : -1;
      j.branch_root = t == 0 && trees[R].branches[b].parent >= 0 && options.topology.branch_root_joints;
      spec.push_back(j);
      parent = static_cast<int>(spec.size()) - 1;
    }
    JointSpec end;
    end.branch = b;
    end.parent = parent;
    if (leaf) {
      end.kind = JointKind::tip;
      end.t = std::max(0, T - 1);
      end.position = T > 0 ? centre_at(b, T - 1) : key_positions(true);
      end.isovalue = T > 0 ? corr[b][T - 1].value
                           : res.reeb[R].nodes[trees[R].branches[b].nodes.back()].value;
    } else {
      end.kind = JointKind::junction;
      end.t = T;  // beyond the last isocurve of the branch
      end.position.resize(N);
      for (int k = 0; k < N; ++k) end.position[k] = node_position(res.reeb[k], trees[k].branches[b].nodes.back());
      end.isovalue = res.reeb[R].nodes[trees[R].branches[b].nodes.back()].value;
    }
    spec.push_back(end);
    end_joint[b] = static_cast<int>(spec.size()) - 1;
  }

  // Junctions and branch roots where the branches' axes meet: the split isocurve lies where the limbs leave
  // the body's surface, but a hip or a pelvis sits where the leg and spine axes meet, inside. Each axis is fit
  // to the centres 0.5 to 2.5 local radii from the junction, per pose.
  auto stretch_axis = [&](int b, int k, bool at_end) {
    std::vector<Eigen::Vector3d> pts;
    const int T = static_cast<int>(corr[b].size());
    if (T == 0) return Axis{};
    const int t_ref = at_end ? T - 1 : 0;
    const double r = corr[b][t_ref].curve[R]->length / (2.0 * M_PI) / unit;
    double radius = 0.0;
    for (int t = 0; t < T; ++t) {
      const double from_end = at_end ? arc[b][T - 1] - arc[b][t] : arc[b][t];
      if (from_end >= 0.5 * r && from_end <= 2.5 * r) {
        pts.push_back(corr[b][t].curve[k]->center);
        radius += corr[b][t].curve[k]->length / (2.0 * M_PI);
      }
    }
    Axis a = fit_axis(pts);
    a.radius = pts.empty() ? 0.0 : radius / static_cast<double>(pts.size());
    return a;
  };
  for (auto& js : spec) {
    if (js.kind != JointKind::junction) continue;
    const int b = js.branch;
    for (int k = 0; k < N; ++k) {
      std::vector<Axis> axes{stretch_axis(b, k, true)};
      for (int c = 0; c < NB; ++c)
        if (effective_parent(c) == b) axes.push_back(stretch_axis(c, k, false));
      // Nearly parallel axes (legs hanging below a spine) meet anywhere along them: the meeting point is
      // trusted only within junction_reach body radii of the junction's Reeb node.
      const Eigen::Vector3d prior = js.position[k];
      const Eigen::Vector3d step = meeting_point(axes, prior, 0.1) - prior;
      const double reach = options.topology.junction_reach * (axes[0].valid ? axes[0].radius : 0.0);
      js.position[k] = prior + (step.norm() > reach ? step * (reach / step.norm()) : step);
    }
  }
  for (auto& js : spec) {
    if (!js.branch_root) continue;
    const int jb = end_joint[trees[R].branches[js.branch].parent];
    for (int k = 0; k < N; ++k) {
      const Axis ax = stretch_axis(js.branch, k, false);
      if (!ax.valid) continue;
      const Eigen::Vector3d& J = spec[jb].position[k];
      if (limb[js.branch]) {
        // A limb's sections reach the body's surface; the limb's root (a hip, a shoulder) lies on its axis
        // about one limb radius further in, never past the junction.
        const Eigen::Vector3d first = js.position[k];
        const Eigen::Vector3d u = ax.direction.dot(J - first) >= 0.0 ? ax.direction : Eigen::Vector3d(-ax.direction);
        js.position[k] = first + std::clamp(u.dot(J - first), 0.0, ax.radius) * u;
        continue;
      }
      const Eigen::Vector3d on_axis = ax.point + ax.direction * ax.direction.dot(J - ax.point);
      // Never behind the junction nor past the branch's first isocurve: between the two.
      const Eigen::Vector3d first = js.position[k];
      const double len = (first - J).norm();
      const double t = len > 0.0 ? std::clamp((on_axis - J).dot(first - J) / (len * len), 0.25, 1.0) : 1.0;
      js.position[k] = J + t * (first - J);
    }
  }

  // Angle filter: drop the straightest valence-2 joint (or symmetric group of joints) while its smallest
  // angle over all poses exceeds the threshold; a group goes only when every member is straight.
  for (;;) {
    std::vector<int> children(spec.size(), 0), child_of(spec.size(), -1);
    for (size_t j = 0; j < spec.size(); ++j)
      if (!spec[j].removed && spec[j].parent >= 0) ++children[spec[j].parent], child_of[spec[j].parent] = static_cast<int>(j);
    std::map<int, double> group_angle;  // per group (or single joint, as -1 - index): most bent member
    for (size_t j = 0; j < spec.size(); ++j) {
      if (spec[j].removed || spec[j].kind != JointKind::joint || children[j] != 1) continue;
      double smallest = 180.0;
      for (int k = 0; k < N; ++k)
        smallest = std::min(smallest, bone_angle_degrees(spec[spec[j].parent].position[k], spec[j].position[k],
                                                         spec[child_of[j]].position[k]));
      const int g = spec[j].group >= 0 ? spec[j].group : -1 - static_cast<int>(j);
      auto it = group_angle.find(g);
      group_angle[g] = it == group_angle.end() ? smallest : std::min(it->second, smallest);
    }
    int worst = 0;
    double worst_angle = options.topology.angle_threshold_degrees;
    bool any = false;
    for (const auto& [g, a] : group_angle)
      if (a > worst_angle) worst_angle = a, worst = g, any = true;
    if (!any) break;
    for (size_t j = 0; j < spec.size(); ++j) {
      if (spec[j].removed || spec[j].kind != JointKind::joint) continue;
      const int g = spec[j].group >= 0 ? spec[j].group : -1 - static_cast<int>(j);
      if (g != worst) continue;
      reporter.debug("angle filter: dropped the joint at isovalue " + std::to_string(spec[j].isovalue) +
                     " of branch " + std::to_string(spec[j].branch) + " (smallest angle " +
                     std::to_string(worst_angle) + " degrees)");
      spec[j].removed = true;
      for (auto& o : spec)
        if (o.parent == static_cast<int>(j)) o.parent = spec[j].parent;
    }
  }

  // Final joint list.
  std::vector<int> new_index(spec.size(), -1);
  for (size_t j = 0; j < spec.size(); ++j)
    if (!spec[j].removed) new_index[j] = static_cast<int>(res.joints.size()), res.joints.push_back({});
  res.initial_positions.assign(N, Eigen::MatrixX3d(res.joints.size(), 3));
  std::map<JointKind, int> counter;
  for (size_t j = 0; j < spec.size(); ++j) {
    if (spec[j].removed) continue;
    ExtractedJoint& J = res.joints[new_index[j]];
    J.kind = spec[j].kind;
    J.branch = spec[j].branch;
    J.parent = spec[j].parent >= 0 ? new_index[spec[j].parent] : -1;
    J.isovalue = spec[j].isovalue;
    J.name = J.kind == JointKind::root ? "root" : std::string(to_string(J.kind)) + "_" + std::to_string(counter[J.kind]++);
    for (int k = 0; k < N; ++k) res.initial_positions[k].row(new_index[j]) = spec[j].position[k].transpose();
  }
  res.timings.joints = seconds_since(t0);

  // 7. Refinement: every corresponding isocurve belongs to the bone whose isovalue interval holds it.
  t0 = Clock::now();
  FitJointsInput fin;
  for (const auto& J : res.joints) fin.parent.push_back(J.parent);
  fin.initial = res.initial_positions;
  for (int b = 0; b < NB; ++b) {
    // Joints along b in order, with their position index t.
    std::vector<std::pair<int, int>> chain;  // (t, final joint index)
    for (size_t j = 0; j < spec.size(); ++j)
      if (!spec[j].removed && spec[j].branch == b && spec[j].kind != JointKind::root) chain.emplace_back(spec[j].t, new_index[j]);
    std::sort(chain.begin(), chain.end());
    for (size_t t = 0; t < corr[b].size(); ++t) {
      int bone = -1;
      for (const auto& [tj, j] : chain)
        if (tj >= static_cast<int>(t)) {
          bone = j;
          break;
        }
      if (bone < 0 || res.joints[bone].parent < 0) continue;
      FitJointsInput::Curve c;
      c.bone = bone;
      // Evenly spread by arc length: the fit's mean distance of a curve to its bone is then the curve's line
      // integral (the paper's), not a mean over the crossings, which crowd where the triangles are small.
      // Measured over remeshing seeds 1-3: triangulation invariance 0.0099 -> 0.0097 of the diagonal, lower
      // on nine of the ten shared sets and equal on the tenth.
      for (int k = 0; k < N; ++k)
        c.points.push_back(resample_isocurve(*corr[b][t].curve[k], options.refine.fit.max_points_per_curve));
      fin.curves.push_back(std::move(c));
    }
  }
  if (options.refine.enabled) {
    FitJointsOptions fit = options.refine.fit;
    fit.num_threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    res.fit = fit_joints(fin, fit);
    res.positions = res.fit.joints;
    res.bone_length = res.fit.bone_length;
    res.bone_length_spread = res.fit.max_relative_length_spread;
  } else {
    res.positions = res.initial_positions;
    res.bone_length = Eigen::VectorXd::Zero(res.joints.size());
    for (size_t j = 0; j < res.joints.size(); ++j) {
      if (res.joints[j].parent < 0) continue;
      double lo = 1e300, hi = 0.0, mean = 0.0;
      for (int k = 0; k < N; ++k) {
        const double l = (res.positions[k].row(j) - res.positions[k].row(res.joints[j].parent)).norm();
        lo = std::min(lo, l), hi = std::max(hi, l), mean += l / N;
      }
      res.bone_length[j] = mean;
      if (mean > 0.0) res.bone_length_spread = std::max(res.bone_length_spread, (hi - lo) / mean);
    }
  }
  res.timings.optimise = seconds_since(t0);
  res.timings.total = seconds_since(t_total);
  reporter.info(std::to_string(res.joints.size()) + " joints, " + std::to_string(NB) + " branches, bone-length spread " +
                std::to_string(res.bone_length_spread));
  return res;
}

}  // namespace hskel
