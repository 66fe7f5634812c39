// Invariance of the whole extraction (SPEC stages 1-7): the same joints, up to the transformation, when the poses are
// moved rigidly, scaled uniformly, their vertices relabelled or their faces reordered, or the poses after the
// reference permuted. The synthetic figure's poses are each meshed on their own grid, so every stage's general path
// (descriptor mapping, extremity matching, limb sections) runs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "hskel/skeleton/extract_skeleton.h"
#include "test_support.h"

namespace hskel {
namespace {

// The tolerance, as a fraction of the reference's bounding-box diagonal.
constexpr double kTolerance = 1e-6;

struct Poses {
  std::vector<Mesh> mesh;
  std::vector<const Mesh*> ptr() const {
    std::vector<const Mesh*> out;
    for (const Mesh& m : mesh) out.push_back(&m);
    return out;
  }
};

Poses figure_poses() {
  const SyntheticFigure& fig = test::cached_synthetic_figure(4, 0.035, 3);
  Poses p;
  for (const auto& pose : fig.poses) p.mesh.push_back(pose.mesh);
  return p;
}

// The extraction with the source chosen automatically (so that the choice is under test too).
const ExtractResult& reference_run() {
  static const ExtractResult r = extract_skeleton(figure_poses().ptr(), -1);
  return r;
}

double diagonal() { return figure_poses().mesh[0].bbox_diagonal(); }

// Largest distance between the joints of `a` mapped by `map` (pose k of a is pose order[k] of b) and those of b,
// over every joint and pose, as a fraction of the diagonal; infinity when the joint trees differ.
template <typename Map>
double largest_joint_difference(const ExtractResult& a, const ExtractResult& b, Map map,
                                const std::vector<int>& order) {
  if (a.joints.size() != b.joints.size()) return std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < a.joints.size(); ++j)
    if (a.joints[j].parent != b.joints[j].parent || a.joints[j].kind != b.joints[j].kind)
      return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (size_t k = 0; k < order.size(); ++k)
    for (Eigen::Index j = 0; j < a.positions[k].rows(); ++j) {
      const Eigen::Vector3d x = map(Eigen::Vector3d(a.positions[k].row(j)));
      worst = std::max(worst, (x - b.positions[order[k]].row(j).transpose()).norm());
    }
  return worst / diagonal();
}

std::vector<int> identity_order(size_t n) {
  std::vector<int> o(n);
  std::iota(o.begin(), o.end(), 0);
  return o;
}

Mesh transformed(const Mesh& m, const Eigen::Matrix3d& A, const Eigen::Vector3d& t) {
  Eigen::MatrixX3d V = (m.V() * A.transpose()).rowwise() + t.transpose();
  return Mesh(V, m.F());
}

TEST(ExtractionInvariance, RigidMotionMovesTheJointsWithThePoses) {
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(2.5, -1.0, 0.75);
  Poses moved;
  for (const Mesh& m : figure_poses().mesh) moved.mesh.push_back(transformed(m, Q, t));
  const ExtractResult r = extract_skeleton(moved.ptr(), -1);
  const double d = largest_joint_difference(
      reference_run(), r, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(Q * x + t); },
      identity_order(moved.mesh.size()));
  EXPECT_LT(d, kTolerance);
}

TEST(ExtractionInvariance, UniformScaleScalesTheJoints) {
  for (const double s : {1e-3, 7.5, 1e3}) {
    Poses scaled;
    for (const Mesh& m : figure_poses().mesh)
      scaled.mesh.push_back(transformed(m, s * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()));
    const ExtractResult r = extract_skeleton(scaled.ptr(), -1);
    const double d = largest_joint_difference(
        reference_run(), r, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(s * x); },
        identity_order(scaled.mesh.size()));
    EXPECT_LT(d, kTolerance) << "scale " << s;
  }
}

TEST(ExtractionInvariance, RelabelledVerticesGiveTheSameJoints) {
  std::mt19937 rng(11);
  Poses relabelled;
  for (const Mesh& m : figure_poses().mesh) {
    std::vector<int> perm(m.num_vertices());  // new index of each old vertex
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    Eigen::MatrixX3d V(m.num_vertices(), 3);
    for (int v = 0; v < m.num_vertices(); ++v) V.row(perm[v]) = m.V().row(v);
    Eigen::MatrixX3i F = m.F();
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int c = 0; c < 3; ++c) F(f, c) = perm[m.F()(f, c)];
    relabelled.mesh.emplace_back(V, F);
  }
  const ExtractResult r = extract_skeleton(relabelled.ptr(), -1);
  const double d = largest_joint_difference(
      reference_run(), r, [](const Eigen::Vector3d& x) { return x; }, identity_order(relabelled.mesh.size()));
  EXPECT_LT(d, kTolerance);
}

TEST(ExtractionInvariance, ReorderedFacesGiveTheSameJoints) {
  std::mt19937 rng(12);
  Poses reordered;
  for (const Mesh& m : figure_poses().mesh) {
    std::vector<int> order(m.num_faces());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Eigen::MatrixX3i F(m.num_faces(), 3);
    for (int f = 0; f < m.num_faces(); ++f) {
      const int shift = static_cast<int>(rng() % 3);  // each face's corners rotated: the same orientation
      for (int c = 0; c < 3; ++c) F(f, c) = m.F()(order[f], (c + shift) % 3);
    }
    reordered.mesh.emplace_back(m.V(), F);
  }
  const ExtractResult r = extract_skeleton(reordered.ptr(), -1);
  const double d = largest_joint_difference(
      reference_run(), r, [](const Eigen::Vector3d& x) { return x; }, identity_order(reordered.mesh.size()));
  EXPECT_LT(d, kTolerance);
}

TEST(ExtractionInvariance, PermutedNonReferencePosesGiveTheSameJoints) {
  const Poses p = figure_poses();
  const std::vector<int> order{0, 3, 1, 2};  // pose k of the original run is pose order[k] here
  Poses permuted;
  permuted.mesh.resize(p.mesh.size());
  for (size_t k = 0; k < p.mesh.size(); ++k) permuted.mesh[order[k]] = p.mesh[k];
  const ExtractResult r = extract_skeleton(permuted.ptr(), -1);
  const double d = largest_joint_difference(reference_run(), r, [](const Eigen::Vector3d& x) { return x; }, order);
  EXPECT_LT(d, kTolerance);
}

}  // namespace
}  // namespace hskel
