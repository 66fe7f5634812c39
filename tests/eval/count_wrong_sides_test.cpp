// Left/right bookkeeping of the benchmark: extremities found on remeshed poses, checked by material point on the
// given poses' shared triangulation.
#include "hskel/eval/count_wrong_sides.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "hskel/core/error.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/mesh/icosphere.h"

namespace hskel {
namespace {

int nearest_vertex(const Mesh& m, const Eigen::RowVector3d& x) {
  return ClosestPointQuery(m).nearest_vertex(x.transpose());
}

TEST(CountWrongSides, SwappedTwinsAreCountedAndKeptOnesAreNot) {
  // Given: a sphere and the same sphere turned (one triangulation). "Remeshed": a finer sphere, turned likewise.
  // Two extremities at +x and -x on the reference; in pose 1 the second pose reports them kept, in pose 2
  // swapped.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Mesh a = icosphere(3), fine = icosphere(4);
  const Mesh a_turned(a.V() * turn.transpose(), a.F()), fine_turned(fine.V() * turn.transpose(), fine.F());
  const std::vector<Mesh> given{a, a_turned, a_turned}, remeshed{fine, fine_turned, fine_turned};
  const Eigen::RowVector3d px(1, 0, 0), nx(-1, 0, 0);
  const Eigen::RowVector3d tpx = px * turn.transpose(), tnx = nx * turn.transpose();
  const std::vector<std::vector<int>> ext{{nearest_vertex(fine, px), nearest_vertex(fine, nx)},
                                          {nearest_vertex(fine_turned, tpx), nearest_vertex(fine_turned, tnx)},
                                          {nearest_vertex(fine_turned, tnx), nearest_vertex(fine_turned, tpx)}};
  const SideCount s = count_wrong_sides(given, remeshed, ext, 0, 0.1);
  EXPECT_EQ(s.checks, 4);
  EXPECT_EQ(s.wrong, 2);  // both extremities of pose 2
  // Pose 2 as the reference: pose 0 and pose 1 now disagree with it.
  EXPECT_EQ(count_wrong_sides(given, remeshed, ext, 2, 0.1).wrong, 4);
}

TEST(CountWrongSides, InvalidInputThrows) {
  const Mesh a = icosphere(2), b = icosphere(3);
  EXPECT_THROW(count_wrong_sides({a, b}, {a, b}, {{0}, {0}}, 0, 0.1), InvalidInput);  // given not one triangulation
  EXPECT_THROW(count_wrong_sides({a, a}, {a, a}, {{0}, {0}}, 2, 0.1), InvalidInput);  // reference out of range
  EXPECT_THROW(count_wrong_sides({a, a}, {a, a}, {{0}, {0, 1}}, 0, 0.1), InvalidInput);
  EXPECT_THROW(count_wrong_sides({a, a}, {a, a}, {{0}, {-1}}, 0, 0.1), InvalidInput);
}

}  // namespace
}  // namespace hskel
