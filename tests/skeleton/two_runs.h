// Two extractions of one character compared: from its poses as given and from the same poses each remeshed to
// a triangulation of its own. Shared by the end-to-end tests (extract_skeleton_test.cpp) and the table of
// benchmark remeshings (tests/regression/extraction_regression_test.cpp).
#pragma once

#include <string>
#include <vector>

#include "hskel/eval/run_benchmark.h"
#include "hskel/mesh/mesh.h"
#include "hskel/skeleton/extract_skeleton.h"

namespace hskel::test {

// Chamfer distance between two runs' joints, over each pose's bounding-box diagonal, mean over the poses
// (poses[k] is pose k of both runs, or a pose of the same surface).
double mean_joints_apart(const ExtractResult& a, const ExtractResult& b, const std::vector<Mesh>& poses);
double mean_joints_apart(const ExtractResult& a, const ExtractResult& b,
                         const std::vector<const Mesh*>& poses);

#ifdef HSKEL_HAVE_CGAL
// Every pose remeshed on its own, about as finely as given, edge lengths 0.9-1.1 times the base by pose
// index.
std::vector<Mesh> remesh_each(const std::vector<Mesh>& poses);

// Where the two runs' sources come from.
enum class SourceChoice {
  given,      // the set's source (or the automatic one of its reference as given), mapped by position
  automatic,  // none: both runs choose their own (as run_benchmark does for a set without one)
};

// A shared set as given and with its poses remeshed, with the source on both.
struct GivenAndRemeshed {
  BenchmarkDataset d;                     // every pose as given
  std::vector<size_t> picked;             // the poses both runs take, in order; picked[0] is their reference
  std::vector<Mesh> remeshed;             // remeshed[i]: pose picked[i] remeshed
  std::vector<const Mesh*> given, poses;  // pose picked[i] as given / remeshed
  int given_source = -1, remeshed_source = -1;  // -1: chosen automatically
};

// Every pose of the set `name` (load_shared_datasets under `data`) remeshed by remesh_each.
GivenAndRemeshed given_and_remeshed(const std::string& data, const std::string& name);

// Poses `picked` (empty: all) of the set `name` remeshed as `hskel benchmark --seed seed --edge-jitter
// edge_jitter` remeshes them (benchmark_edge_factors, test::remesh_like_the_benchmark).
GivenAndRemeshed benchmark_remeshing(const std::string& data, const std::string& name, unsigned seed,
                                     double edge_jitter = 0.1, const std::vector<size_t>& picked = {},
                                     SourceChoice source = SourceChoice::given);

// Both runs' skeletons and the mean distance between their joints (mean_joints_apart).
struct BothRuns {
  ExtractResult given, remeshed;
  double apart = 0.0;
};

BothRuns extract_both(const GivenAndRemeshed& s, const ExtractOptions& o = {});

// The first joint below the root (a neck's), averaged over the poses: the distance between the two runs' over
// each pose's diagonal; infinite when either run has none.
double neck_joints_apart(const BothRuns& r, const std::vector<const Mesh*>& poses);

// Each extremity of the remeshed poses lies on the reference's limb. The poses as given share one
// triangulation, so the reference's extremity is one material point in all of them, and each remeshed pose's
// extremity must lie within `tolerance` of the diagonal of it (else it is another limb's: left and right
// swapped, or a hoof taken for the tail). r is the run on `remeshed`, pose picked[i] of d remeshed.
void expect_extremities_on_their_limbs(const BenchmarkDataset& d, const std::vector<size_t>& picked,
                                       const std::vector<Mesh>& remeshed, const ExtractResult& r,
                                       const std::string& label, double tolerance = 0.05);
#endif

}  // namespace hskel::test
