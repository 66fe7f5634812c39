#include "two_runs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

#include "hskel/eval/shared_datasets.h"
#include "hskel/eval/skeleton_metrics.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/skeleton/map_source.h"
#include "hskel/skeleton/pose_geometry.h"
#include "test_support.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel::test {

double mean_joints_apart(const ExtractResult& a, const ExtractResult& b,
                         const std::vector<const Mesh*>& poses) {
  double apart = 0.0;
  for (size_t k = 0; k < poses.size(); ++k)
    apart += chamfer_joint_to_joint(a.positions[k], b.positions[k]) / poses[k]->bbox_diagonal();
  return apart / static_cast<double>(poses.size());
}

double mean_joints_apart(const ExtractResult& a, const ExtractResult& b, const std::vector<Mesh>& poses) {
  std::vector<const Mesh*> p;
  for (const Mesh& m : poses) p.push_back(&m);
  return mean_joints_apart(a, b, p);
}

#ifdef HSKEL_HAVE_CGAL
std::vector<Mesh> remesh_each(const std::vector<Mesh>& poses) {
  std::vector<Mesh> out;
  for (size_t k = 0; k < poses.size(); ++k) {
    IsotropicRemeshOptions o;
    o.target_edge_length = 1.08 * std::sqrt(4.0 * poses[k].area() / (std::sqrt(3.0) * poses[k].num_faces())) *
                           (1.0 + 0.05 * (static_cast<double>(k % 5) - 2.0));
    out.push_back(isotropic_remesh(poses[k], o));
  }
  return out;
}

namespace {

// The pointers and sources of s, whose d, picked and remeshed are set.
void finish(GivenAndRemeshed& s, SourceChoice source) {
  for (size_t k : s.picked) s.given.push_back(&s.d.poses[k]);
  for (const Mesh& m : s.remeshed) s.poses.push_back(&m);
  if (source == SourceChoice::automatic) return;
  const Mesh& ref = *s.given[0];
  s.given_source = s.d.source_vertex >= 0 && s.picked[0] == 0 ? s.d.source_vertex
                                                              : choose_source(pose_geometry(ref)).vertex;
  s.remeshed_source =
      ClosestPointQuery(s.remeshed[0]).nearest_vertex(ref.V().row(s.given_source).transpose());
}

std::vector<size_t> all_poses(const BenchmarkDataset& d) {
  std::vector<size_t> all(d.poses.size());
  std::iota(all.begin(), all.end(), size_t{0});
  return all;
}

}  // namespace

GivenAndRemeshed given_and_remeshed(const std::string& data, const std::string& name) {
  GivenAndRemeshed s;
  s.d = load_shared_datasets(data, {name})[0];
  s.picked = all_poses(s.d);
  s.remeshed = remesh_each(s.d.poses);
  finish(s, SourceChoice::given);
  return s;
}

GivenAndRemeshed benchmark_remeshing(const std::string& data, const std::string& name, unsigned seed,
                                     double edge_jitter, const std::vector<size_t>& picked,
                                     SourceChoice source) {
  GivenAndRemeshed s;
  s.d = load_shared_datasets(data, {name})[0];
  s.picked = picked.empty() ? all_poses(s.d) : picked;
  const std::vector<double> all = benchmark_edge_factors(s.d.name, s.d.poses.size(), seed, edge_jitter);
  std::vector<double> factor;
  for (size_t k : s.picked) factor.push_back(all.at(k));
  s.remeshed = remesh_like_the_benchmark(s.d, s.picked, factor);
  finish(s, source);
  return s;
}

BothRuns extract_both(const GivenAndRemeshed& s, const ExtractOptions& o) {
  BothRuns r;
  r.given = extract_skeleton(s.given, s.given_source, o);
  r.remeshed = extract_skeleton(s.poses, s.remeshed_source, o);
  r.apart = mean_joints_apart(r.given, r.remeshed, s.given);
  return r;
}

double neck_joints_apart(const BothRuns& r, const std::vector<const Mesh*>& poses) {
  auto neck = [](const ExtractResult& x) {
    for (size_t j = 0; j < x.joints.size(); ++j)
      if (x.joints[j].kind == JointKind::joint && x.joints[j].parent >= 0 &&
          x.joints[x.joints[j].parent].kind == JointKind::root)
        return static_cast<int>(j);
    return -1;
  };
  const int a = neck(r.given), b = neck(r.remeshed);
  if (a < 0 || b < 0) return std::numeric_limits<double>::infinity();
  double apart = 0.0;
  for (size_t k = 0; k < poses.size(); ++k)
    apart +=
        (r.given.positions[k].row(a) - r.remeshed.positions[k].row(b)).norm() / poses[k]->bbox_diagonal();
  return apart / static_cast<double>(poses.size());
}

void expect_extremities_on_their_limbs(const BenchmarkDataset& d, const std::vector<size_t>& picked,
                                       const std::vector<Mesh>& remeshed, const ExtractResult& r,
                                       const std::string& label, double tolerance) {
  std::vector<std::unique_ptr<ClosestPointQuery>> given;
  for (size_t k : picked) given.push_back(std::make_unique<ClosestPointQuery>(d.poses[k]));
  for (size_t e = 0; e < r.constraints.size(); ++e) {
    const int point =
        given[0]->nearest_vertex(remeshed[0].V().row(r.poses[0].extremity_vertices[e]).transpose());
    for (size_t i = 1; i < picked.size(); ++i) {
      const Mesh& given_pose = d.poses[picked[i]];
      const int found =
          given[i]->nearest_vertex(remeshed[i].V().row(r.poses[i].extremity_vertices[e]).transpose());
      EXPECT_LT((given_pose.V().row(found) - given_pose.V().row(point)).norm(),
                tolerance * given_pose.bbox_diagonal())
          << label << ": extremity " << e << " in pose " << picked[i] << " is another limb's";
    }
  }
}
#endif

}  // namespace hskel::test
