// The one-run benchmark protocol (issue 4 item 3): for each data set, every pose is remeshed to its own
// triangulation (edge length jittered per pose from a fixed seed), the skeleton is extracted from the remeshed
// poses and from the poses as given, and both are scored:
//   - per-stage seconds (the paper's Table 1 columns: map source, harmonic, Reeb graph, joints, optimise),
//     peak resident memory of the extraction, joint count, bone-length spread across poses;
//   - against ground truth where the set has one: CD-J2J, CD-J2B, CD-B2B (fractions of each pose's bounding-box
//     diagonal, averaged over poses) and Hungarian precision / recall within `tolerance` x diagonal;
//   - triangulation invariance: CD-J2J between the joints from the given poses and from the remeshed poses;
//   - left/right: remeshed extremities on another limb than the reference's (sets whose given poses share one
//     triangulation);
//   - the ratio of our total to the paper's Table 1 figure where the paper has one;
//   - the paper's method (ExtractOptions::paper(): every hskel addition off) on the same remeshed poses,
//     scored by the same columns;
//   - a peer (the static-mesh skeleton a user would reach for, e.g. CGAL's mean-curvature-flow skeleton) on the
//     reference pose as given, scored by the same metrics and timed.
// Remeshing and the peer are injected (BenchmarkHooks) so that this library stays free of the GPL CGAL target;
// without them those columns are left empty (NaN) and the report says so.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/eval/skeleton_metrics.h"
#include "hskel/mesh/mesh.h"
#include "hskel/rig/build_rig.h"
#include "hskel/skeleton/extract_skeleton.h"

namespace hskel {

// One multi-pose set. Pose 0 is the reference.
struct BenchmarkDataset {
  std::string name;
  std::vector<std::string> files;  // where the poses come from (reported only)
  std::vector<Mesh> poses;         // >= 2
  int source_vertex = -1;          // on poses[0]; -1 = chosen automatically (choose_source)
  std::string source_note;         // how the source was picked, e.g. "nose: vertex of largest z"
  std::vector<Skeleton> truth;     // empty, or one ground-truth skeleton per pose (same joints in every pose)
  double paper_seconds = 0.0;      // the paper's Table 1 total for this setting; 0 when it has none
  int remesh_faces = 0;            // target triangles per remeshed pose; 0 = the reference's face count
};

struct BenchmarkHooks {
  // Remeshes a pose to about the given edge length (mesh units). Empty: no remeshed run.
  std::function<Mesh(const Mesh&, double target_edge_length)> remesh;
  // The peer's skeleton of one mesh. Empty: no peer row.
  std::function<Skeleton(const Mesh&)> peer;
  std::string peer_name = "peer";
};

struct BenchmarkOptions {
  unsigned seed = 1;           // fixes the per-pose edge-length jitter
  double edge_jitter = 0.1;    // each pose's edge length is the target x (1 + edge_jitter x u), u in [-1, 1]
  double tolerance = 0.05;     // precision / recall matching tolerance, fraction of the diagonal
  ExtractOptions extract;      // passed to every extraction but the paper row's
  // Also run the paper's method on the remeshed poses (BenchmarkRow::paper): ExtractOptions::paper() with the
  // reference and the threads of `extract`.
  bool paper_row = true;
  // Also build the rig on the remeshed poses and score its reconstruction (BenchmarkRow::rig), where the poses as
  // given share one triangulation; with rig_leave_one_out, every pose left out of the weights' fit in turn too.
  bool rig = true;
  bool rig_leave_one_out = true;
  RigOptions rig_options;
  // When set, every remeshed pose is written there as <set>_<pose>.obj, and where both runs of a set succeed,
  // their skeletons as <set>_given.json and <set>_remeshed.json (the skeleton.json schema).
  std::string remeshed_dir;
  bool is_valid(std::string* why) const;
};

constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

// One skeleton extraction (or one peer run) and its scores.
struct BenchmarkRun {
  bool ran = false;            // false: not attempted (no hook) or failed (then `error` says why)
  std::string error;
  int poses = 0;
  double faces = 0.0;          // mean triangles per pose
  int joints = 0;
  ExtractTimings timings;      // the peer fills only `total`
  // Peak resident memory while this run worked, above the resident size when it started (the data sets
  // already loaded by the caller are not counted); NaN where the system cannot reset the peak.
  double peak_mb = kNotMeasured;
  double length_spread = kNotMeasured;
  bool scored = false;         // true when the set has ground truth
  SkeletonScore score;
};

// The rig built on the remeshed poses, scored against the true material correspondence (rig_metrics.h): every
// error over its pose's diagonal, the RMSE a mean over the poses but the reference, the max the largest vertex error.
struct RigRun {
  bool ran = false;  // false: not attempted (no remeshed run, no shared triangulation) or failed (`error`)
  std::string error;
  double seconds = kNotMeasured;  // build_rig
  double peak_mb = kNotMeasured;  // resident memory it added at its peak
  double heat_rmse = kNotMeasured, heat_max = kNotMeasured;      // bone-heat weights
  double fitted_rmse = kNotMeasured, fitted_max = kNotMeasured;  // weights fitted to the poses
  double loo_rmse = kNotMeasured, loo_max = kNotMeasured;        // each pose left out of the fit
  double correspondence = kNotMeasured;  // the rig's correspondence against the truth, RMSE
  double segmentation = kNotMeasured;    // labels agreeing across poses (segmentation_agreement)
};

struct BenchmarkRow {
  std::string name;
  std::string source_note;
  int truth_joints = 0;        // 0 without ground truth
  double paper_seconds = 0.0;
  double remesh_seconds = kNotMeasured;  // remeshing all poses (not part of the extraction times)
  BenchmarkRun given;          // the poses as given
  BenchmarkRun remeshed;       // every pose remeshed to its own triangulation: the headline run
  BenchmarkRun paper;          // the paper's method on the same remeshed poses (BenchmarkOptions::paper_row)
  BenchmarkRun peer;           // the peer on the reference pose as given
  std::string peer_name;
  // Mean over poses of CD-J2J(given joints, remeshed joints) / diagonal; NaN when either run is missing.
  double invariance_cd_j2j = kNotMeasured;
  // The source of each remeshed pose against the source of the same pose as given (both runs' own choices, in that
  // pose's coordinates), / diagonal: the mean and the largest over the poses; NaN when either run is missing. Where
  // the poses as given share one triangulation their sources are one vertex index, the same material point.
  double source_error_mean = kNotMeasured, source_error_max = kNotMeasured;
  // Left/right: where the poses as given share one triangulation (so a vertex index is a material point), each
  // remeshed pose's extremity is mapped back to the given pose and compared with the reference's extremity at
  // the same index: more than twice the tolerance apart counts as a wrong side (a swapped twin or another limb).
  // -1 when not measured.
  int wrong_sides = -1, side_checks = 0;
  RigRun rig;                  // the rig on the remeshed poses (BenchmarkOptions::rig)
};

// Runs the protocol on every data set, in order. A set whose extraction throws keeps its row with the error
// message (the run goes on with the next set). Progress: stage "benchmark", one step per set. Throws
// InvalidInput for invalid options or a data set with fewer than two poses or a truth of the wrong size, IoError
// when remeshed_dir is set and a pose or a skeleton cannot be written there.
std::vector<BenchmarkRow> run_benchmark(const std::vector<BenchmarkDataset>& datasets, const BenchmarkHooks& hooks,
                                        const BenchmarkOptions& options = {},
                                        const Reporter& reporter = silent_reporter());

// Each pose's edge-length factor in the benchmark's remeshing of the set `set_name` with `poses` poses: 1 +
// edge_jitter x u, u in [-1, 1] drawn per pose in order from one generator seeded by the seed and the set's name
// (so a subset of the sets gets the same triangulations as the full run). run_benchmark remeshes pose k to the
// base edge length (see BenchmarkDataset::remesh_faces) times factor k. Throws InvalidInput when edge_jitter is
// not in [0, 1).
std::vector<double> benchmark_edge_factors(const std::string& set_name, size_t poses, unsigned seed,
                                           double edge_jitter);

// The rows as one markdown table followed by notes on the columns: per set, a row for each run that was
// attempted (hskel on the remeshed poses, the paper's method on them, hskel on the poses as given, the peer).
std::string benchmark_markdown(const std::vector<BenchmarkRow>& rows);

// The rows as JSON text: {"format":"hskel-benchmark","version":1,"rows":[...]} (NaN written as null). A row's
// runs are "given", "remeshed", "paper" (the paper's method; "paper_seconds" and "paper_over_ours" are about
// the paper's Table 1 time) and, where it ran, "peer".
std::string benchmark_json(const std::vector<BenchmarkRow>& rows, const BenchmarkOptions& options);

}  // namespace hskel
