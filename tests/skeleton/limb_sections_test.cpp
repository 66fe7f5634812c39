// Limb sections on a capsule, whose answer is known: the level sets of the distance from the pole are circles
// of the capsule's radius, centred on its axis, at height 1 - (d - pi r / 2) past the cap.
#include "skeleton/limb_sections.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hskel/core/error.h"
#include "hskel/skeleton/pose_geometry.h"
#include "hskel/synth/marching_tetrahedra.h"

namespace hskel {
namespace {

constexpr double kRadius = 0.2;  // capsule around the segment z in [0, 1] of the z axis

Mesh capsule() {
  const ImplicitFunction phi = [](const Eigen::Vector3d& x) {
    const double z = std::clamp(x.z(), 0.0, 1.0);
    return (x - Eigen::Vector3d(0.0, 0.0, z)).norm() - kRadius;
  };
  const IsoGrid grid = iso_grid_around({-kRadius, -kRadius, -kRadius}, {kRadius, kRadius, 1.0 + kRadius}, 0.025, 2,
                                       {0.37, 0.61, 0.23});
  const IsoSurface s = marching_tetrahedra(phi, grid);
  return Mesh(s.V, s.F);
}

struct CapsuleSections {
  Mesh mesh;
  std::vector<Isocurve> sections;
  double step = 0.01;
};

const CapsuleSections& capsule_sections() {
  static const CapsuleSections c = [] {
    CapsuleSections r;
    r.mesh = capsule();
    Eigen::Index tip = 0;
    r.mesh.V().col(2).maxCoeff(&tip);
    const PoseGeometry g = pose_geometry(r.mesh);
    r.sections = limb_sections(r.mesh, g.geodesic->distance({static_cast<int>(tip)}), r.step, 100);
    return r;
  }();
  return c;
}

TEST(LimbSections, CircleOfTheCapsuleRadiusCentredOnTheAxis) {
  const CapsuleSections& c = capsule_sections();
  ASSERT_EQ(c.sections.size(), 100u);
  const double cap = M_PI / 2.0 * kRadius;
  int checked = 0;
  for (size_t j = 0; j < c.sections.size(); ++j) {
    const double d = (j + 1) * c.step;
    if (d < cap + kRadius || d > cap + 1.0 - kRadius) continue;  // the cylinder, away from both caps
    const Isocurve& s = c.sections[j];
    ASSERT_TRUE(s.closed) << "d = " << d;
    EXPECT_NEAR(s.length / (2.0 * M_PI), kRadius, 0.02 * kRadius) << "d = " << d;
    EXPECT_LT(std::hypot(s.center.x(), s.center.y()), 0.01) << "d = " << d;
    // Heat-method distances are within a few percent of the geodesic distance.
    EXPECT_NEAR(s.center.z(), 1.0 - (d - cap), 0.04 * d) << "d = " << d;
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(LimbSections, CapRimIsAQuarterCircleFromThePole) {
  const CapsuleSections& c = capsule_sections();
  const int j = cap_section(c.sections, c.step);
  // The rim is at pi/2 r = 0.314 from the pole, around the centre of the cap's sphere (0, 0, 1).
  EXPECT_NEAR((j + 1) * c.step, M_PI / 2.0 * kRadius, 0.03);
  EXPECT_NEAR((c.sections[j].center - Eigen::Vector3d(0.0, 0.0, 1.0)).norm(), 0.0, 0.03);
}

// The rim's rule on section lengths alone (distance (j + 1) * step, ratio = distance / (length / 4)).
TEST(LimbSections, CapRimOfAFlatCapIsItsPeak) {
  auto sections_with_ratios = [](const std::vector<double>& ratio) {
    std::vector<Isocurve> s(ratio.size());
    for (size_t j = 0; j < ratio.size(); ++j) s[j].length = ratio[j] > 0.0 ? 4.0 * (j + 1) / ratio[j] : 0.0;
    return s;
  };
  // A hemisphere-like cap: the first section at ratio 1.
  EXPECT_EQ(cap_section(sections_with_ratios({0.6, 0.8, 0.95, 1.02, 1.1}), 1.0), 3);
  // A flat cap (a lion's head from its nose): the ratio peaks at 0.99 and falls; its peak is the rim.
  EXPECT_EQ(cap_section(sections_with_ratios({0.6, 0.8, 0.97, 0.99, 0.97, 0.95}), 1.0), 3);
  // Still rising at the last section, or never within 10% of a rim: none.
  EXPECT_EQ(cap_section(sections_with_ratios({0.6, 0.8, 0.9, 0.95}), 1.0), 4);
  EXPECT_EQ(cap_section(sections_with_ratios({0.6, 0.8, 0.85, 0.8}), 1.0), 4);
  // Sections past the far end (length 0) end the search.
  EXPECT_EQ(cap_section(sections_with_ratios({0.6, 0.95, 0.0, 0.0}), 1.0), 4);
}

TEST(LimbSections, FieldOnCurveInterpolatesAlongEdges) {
  const CapsuleSections& c = capsule_sections();
  const Isocurve& s = c.sections[60];
  const CurveFieldStats z = field_on_curve(c.mesh, c.mesh.V().col(2), s);
  EXPECT_NEAR(z.mean, s.center.z(), 1e-3);
  EXPECT_GE(z.max, z.mean);
  double top = -1e300;
  for (Eigen::Index p = 0; p < s.points.rows(); ++p) top = std::max(top, s.points(p, 2));
  EXPECT_NEAR(z.max, top, 1e-12);
}

TEST(LimbSections, PastTheFarEndSectionsAreEmpty) {
  const CapsuleSections& c = capsule_sections();
  Eigen::Index tip = 0;
  c.mesh.V().col(2).maxCoeff(&tip);
  const PoseGeometry g = pose_geometry(c.mesh);
  // The capsule is 1 + pi r ~ 1.63 long from pole to pole: sections beyond are empty.
  const std::vector<Isocurve> s = limb_sections(c.mesh, g.geodesic->distance({static_cast<int>(tip)}), 0.05, 40);
  EXPECT_GT(s[29].length, 0.0);   // d = 1.5
  EXPECT_EQ(s[35].length, 0.0);   // d = 1.8
  EXPECT_EQ(s[39].length, 0.0);
}

// The lengths of sections of given radii (2 pi r; 0: past the far end).
std::vector<double> sections_of_radius(const std::vector<double>& radius) {
  std::vector<double> s(radius.size());
  for (size_t j = 0; j < radius.size(); ++j) s[j] = 2.0 * M_PI * radius[j];
  return s;
}

// A limb of radius 0.05 up to section 40 that then widens into the body by 10% of that a section: with growth
// 0.25 it ends where the mean radius over +-2 sections passes 0.0625, at section 42. One pose whose sections at
// the saddle (start 30) are thinner (0.035: a hand's sections measured from another finger's tip) would end at 33
// against its own radius there; against the poses' median it ends with the others.
TEST(LimbSections, OnePosesThinLoopAtTheSaddleDoesNotEndItsLimbEarly) {
  std::vector<double> clean(60);
  for (int j = 0; j < 60; ++j) clean[j] = j < 40 ? 0.05 : 0.05 * (1.0 + 0.1 * (j - 39));
  std::vector<double> thin = clean;
  for (int j = 25; j <= 30; ++j) thin[j] = 0.035;
  std::vector<std::vector<double>> poses;
  for (int k = 0; k < 5; ++k) poses.push_back(sections_of_radius(k == 3 ? thin : clean));
  const std::vector<int> ends = limb_section_ends(poses, std::vector<int>(5, 30), 0.25);
  ASSERT_EQ(ends.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(ends[k], 42) << "pose " << k;
  // Alone, the thin pose ends against its own radius at the saddle.
  EXPECT_EQ(limb_section_ends({poses[3]}, {30}, 0.25)[0], 33);
}

TEST(LimbSections, SectionEndsStayWithinThePosesSections) {
  std::vector<double> radius(60, 0.05);
  for (int j = 35; j < 60; ++j) radius[j] = 0.0;  // the surface ends after 35 sections
  const std::vector<int> ends = limb_section_ends({sections_of_radius(radius)}, {50}, 0.25);
  EXPECT_EQ(ends[0], 35);
  std::vector<double> wide(60, 0.05);
  EXPECT_EQ(limb_section_ends({sections_of_radius(wide)}, {30}, 0.25)[0], 60);  // never wider: every section
}

TEST(LimbSections, InvalidArgumentsThrow) {
  const CapsuleSections& c = capsule_sections();
  const Eigen::VectorXd d = Eigen::VectorXd::Zero(c.mesh.num_vertices());
  EXPECT_THROW(limb_sections(c.mesh, d, 0.0, 10), InvalidInput);
  EXPECT_THROW(limb_sections(c.mesh, d, 0.1, -1), InvalidInput);
  EXPECT_THROW(limb_sections(c.mesh, Eigen::VectorXd::Zero(3), 0.1, 10), InvalidInput);
  EXPECT_THROW(limb_section_ends({{}, {}}, {0}, 0.25), InvalidInput);
  EXPECT_THROW(limb_section_ends({{}}, {0}, -0.1), InvalidInput);
}

}  // namespace
}  // namespace hskel
