// Reeb graphs whose truth is known: a path (sphere, open cylinder), a cycle with two branches between the
// saddles (standing torus), a loop made by the boundary (cylinder cut across), a "Y" (sphere with two horns);
// invariance under vertex relabelling; NaN components; handles inside one band; branches; failure paths.
#include "hskel/reeb/reeb_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "hskel/core/error.h"
#include "hskel/geometry/curvature.h"
#include "hskel/harmonic/harmonic_field.h"
#include "reeb_fixtures.h"

namespace hskel {
namespace {

// Valences of the key nodes, sorted.
std::vector<int> key_valences(const ReebGraph& g) {
  std::vector<int> out;
  for (int k : g.key_nodes) out.push_back(g.valence(k));
  std::sort(out.begin(), out.end());
  return out;
}

int count_kind(const ReebGraph& g, ReebNodeKind kind) {
  return static_cast<int>(
      std::count_if(g.nodes.begin(), g.nodes.end(), [&](const ReebNode& n) { return n.kind == kind; }));
}

// Structural invariants every graph satisfies.
void expect_consistent(const ReebGraph& g) {
  int degree_sum = 0;
  for (size_t v = 0; v < g.nodes.size(); ++v) degree_sum += g.valence(static_cast<int>(v));
  EXPECT_EQ(degree_sum, 2 * static_cast<int>(g.arcs.size()));
  EXPECT_EQ(g.num_loops,
            static_cast<int>(g.arcs.size()) - static_cast<int>(g.nodes.size()) + g.num_components);
  for (const ReebArc& a : g.arcs) {
    EXPECT_LE(g.nodes[a.lower].value, g.nodes[a.upper].value);
  }
  for (size_t l = 0; l < g.levels.size(); ++l) {
    if (l > 0) {
      EXPECT_LT(g.levels[l - 1].value, g.levels[l].value);
    }
    ASSERT_EQ(g.levels[l].nodes.size(), g.levels[l].curves.size());
    for (size_t c = 0; c < g.levels[l].curves.size(); ++c) {
      const ReebNode& n = g.nodes[g.node_of(static_cast<int>(l), static_cast<int>(c))];
      EXPECT_EQ(n.kind, ReebNodeKind::isocurve);
      EXPECT_EQ(n.level, static_cast<int>(l));
      EXPECT_EQ(n.curve, static_cast<int>(c));
    }
  }
  // Branches use every arc once.
  std::vector<int> used(g.arcs.size(), 0);
  for (const ReebBranch& b : reeb_branches(g)) {
    ASSERT_EQ(b.arcs.size() + 1, b.nodes.size());
    for (size_t k = 0; k < b.arcs.size(); ++k) {
      ++used[b.arcs[k]];
      EXPECT_EQ(g.opposite(b.arcs[k], b.nodes[k]), b.nodes[k + 1]);
    }
    for (size_t k = 1; k + 1 < b.nodes.size(); ++k) EXPECT_EQ(g.valence(b.nodes[k]), 2);
  }
  for (int u : used) EXPECT_EQ(u, 1);
}

TEST(ReebGraph, SphereHeightIsAPath) {
  const double r = 1.5;
  const Mesh m = test::icosphere(4, r);
  const Eigen::VectorXd f = test::height(m, test::near_z());
  const ReebGraph g = reeb_graph(m, f, mean_curvature(m), gaussian_curvature(m));
  expect_consistent(g);
  EXPECT_EQ(g.num_loops, 0);
  EXPECT_EQ(g.num_components, 1);
  EXPECT_EQ(key_valences(g), (std::vector<int>{1, 1}));
  EXPECT_EQ(count_kind(g, ReebNodeKind::minimum), 1);
  EXPECT_EQ(count_kind(g, ReebNodeKind::maximum), 1);
  EXPECT_EQ(count_kind(g, ReebNodeKind::junction), 0);
  // 199 uniform levels, each one circle; leaves at the poles.
  EXPECT_EQ(g.levels.size(), 199u);
  for (const ReebLevel& l : g.levels) EXPECT_EQ(l.curves.size(), 1u);
  for (int k : g.key_nodes) EXPECT_NEAR(std::abs(g.nodes[k].position.dot(test::near_z())), r, 1e-2 * r);
  const std::vector<ReebBranch> branches = reeb_branches(g);
  ASSERT_EQ(branches.size(), 1u);
  EXPECT_EQ(branches[0].nodes.size(), g.nodes.size());
  EXPECT_EQ(g.nodes[branches[0].nodes.front()].kind, ReebNodeKind::minimum);
  // Curvature integrals are carried by the isocurves.
  const Isocurve& mid = g.levels[99].curves[0];
  EXPECT_NEAR(mid.integral_K, mid.length / (r * r), 0.03 * mid.length / (r * r));
}

TEST(ReebGraph, StandingTorusIsACycleBetweenTheSaddles) {
  const Mesh m = test::standing_torus();
  const Eigen::VectorXd z = m.V().col(2);
  const ReebGraph g = reeb_graph(m, z);
  expect_consistent(g);
  EXPECT_EQ(g.num_loops, 1);
  EXPECT_EQ(g.unresolved_loops, 0);
  EXPECT_EQ(key_valences(g), (std::vector<int>{1, 1, 3, 3}));
  // The valence-3 nodes sit at the saddles' values (critical levels bracket them).
  std::vector<double> saddle_values;
  for (const CriticalVertex& c : g.critical.critical)
    if (c.type == CriticalType::saddle) saddle_values.push_back(c.value);
  ASSERT_EQ(saddle_values.size(), 2u);
  for (int k : g.key_nodes) {
    if (g.valence(k) != 3) continue;
    const double d = std::min(std::abs(g.nodes[k].value - saddle_values[0]),
                              std::abs(g.nodes[k].value - saddle_values[1]));
    EXPECT_LT(d, 1e-3 * (g.max_value - g.min_value));
  }
  // Branches: minimum-saddle, two between the saddles, saddle-maximum.
  const std::vector<ReebBranch> branches = reeb_branches(g);
  ASSERT_EQ(branches.size(), 4u);
  int between = 0;
  for (const ReebBranch& b : branches)
    between += g.valence(b.nodes.front()) == 3 && g.valence(b.nodes.back()) == 3;
  EXPECT_EQ(between, 2);
  // Between the saddles every level has two curves (left and right side of the ring).
  for (const ReebLevel& l : g.levels) {
    if (l.value > saddle_values[0] + 0.05 && l.value < saddle_values[1] - 0.05) {
      EXPECT_EQ(l.curves.size(), 2u);
    }
  }
  // Each saddle is alone in its band: the levels on either side are within the critical offset (at least
  // one of them a saddle level) and no other vertex value lies between them.
  for (double s : saddle_values) {
    auto above = std::upper_bound(g.levels.begin(), g.levels.end(), s,
                                  [](double v, const ReebLevel& l) { return v < l.value; });
    ASSERT_TRUE(above != g.levels.begin() && above != g.levels.end());
    const auto below = above - 1;
    EXPECT_TRUE(above->saddle_vertex >= 0 || below->saddle_vertex >= 0);
    EXPECT_LT(above->value - below->value, 2e-3 * (g.max_value - g.min_value));
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (z[v] >= below->value && z[v] < above->value) {
        EXPECT_EQ(z[v], s);
      }
    }
  }
  for (const ReebLevel& l : g.levels)
    for (int v = 0; v < m.num_vertices(); ++v) ASSERT_NE(l.value, z[v]);
}

TEST(ReebGraph, WithoutCriticalLevelsTheTorusStillHasItsLoop) {
  const Mesh m = test::standing_torus();
  ReebGraphOptions o;
  o.include_critical_levels = false;
  for (int n : {2, 3, 7, 50}) {
    o.num_levels = n;
    const ReebGraph g = reeb_graph(m, m.V().col(2), {}, {}, o);
    expect_consistent(g);
    EXPECT_EQ(g.num_loops, 1) << "n=" << n;
  }
}

TEST(ReebGraph, OpenCylinderIsAPath) {
  const Mesh m = test::open_cylinder(1.0, 3.0, 32, 30);
  const Eigen::VectorXd z = m.V().col(2);  // ties on every ring, and levels through rings
  ReebGraphOptions o;
  o.num_levels = 60;  // a multiple of the 30 rings: many uniform levels fall on vertex values
  const ReebGraph g = reeb_graph(m, z, {}, {}, o);
  expect_consistent(g);
  EXPECT_EQ(g.num_loops, 0);
  EXPECT_EQ(key_valences(g), (std::vector<int>{1, 1}));
  for (const ReebLevel& l : g.levels) {
    ASSERT_EQ(l.curves.size(), 1u) << "level " << l.value;
    EXPECT_TRUE(l.curves[0].closed);
    EXPECT_NEAR(l.curves[0].length, 2.0 * M_PI, 0.01 * 2.0 * M_PI);
  }
  // The ends are the border rings: leaves at their centres, on the axis.
  for (int k : g.key_nodes) {
    EXPECT_LT(g.nodes[k].position.head<2>().norm(), 1e-9);
    EXPECT_NEAR(std::abs(g.nodes[k].position.z() - 1.5), 1.5, 1e-12);
  }
}

TEST(ReebGraph, CylinderCutAcrossHasALoopFromItsBorder) {
  // f = x + 0.3 z on a cylinder of height 2 along z: the level arcs split where they touch the top border
  // (x = -1) and merge again at the bottom border (x = 1): one loop, with no handle at all.
  const Mesh m = test::open_cylinder(1.0, 2.0, 48, 30);
  const Eigen::VectorXd f = m.V() * Eigen::Vector3d(1.0, 0.01, 0.3);
  const ReebGraph g = reeb_graph(m, f);
  expect_consistent(g);
  EXPECT_EQ(g.num_loops, 1);
  EXPECT_EQ(key_valences(g), (std::vector<int>{1, 1, 3, 3}));
  for (const ReebLevel& l : g.levels)
    for (const Isocurve& c : l.curves) EXPECT_FALSE(c.closed);
}

TEST(ReebGraph, TwoHornsMakeAY) {
  const Mesh m = test::two_horns();
  const Eigen::VectorXd f = test::height(m, test::near_z());
  const ReebGraph g = reeb_graph(m, f);
  expect_consistent(g);
  EXPECT_EQ(g.num_loops, 0);
  EXPECT_EQ(key_valences(g), (std::vector<int>{1, 1, 1, 3}));
  EXPECT_EQ(count_kind(g, ReebNodeKind::maximum), 2);
  EXPECT_EQ(count_kind(g, ReebNodeKind::minimum), 1);
  // The split is between the horns, above the centre of the sphere.
  for (int k : g.key_nodes)
    if (g.valence(k) == 3) {
      EXPECT_GT(g.nodes[k].position.z(), 0.8);
      EXPECT_LT(std::abs(g.nodes[k].position.x()), 0.1);
    } else {
      EXPECT_EQ(g.nodes[k].kind == ReebNodeKind::isocurve, false);
    }
  EXPECT_EQ(reeb_branches(g).size(), 3u);
}

TEST(ReebGraph, HarmonicFieldOfTwoHornsIsAY) {
  // The pipeline's own input (SPEC stages 2-4): source at the bottom, extremities at the horn tips.
  const Mesh m = test::two_horns(5);
  int source = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.V()(v, 2) < m.V()(source, 2)) source = v;
  const HarmonicFieldResult h = harmonic_field(m, source);
  ASSERT_EQ(h.extremities.size(), 2u) << "stage 2 found other extremities than the horn tips";
  const ReebGraph g = reeb_graph(m, h.f, h.operators.mean_curvature, h.operators.gaussian_curvature);
  expect_consistent(g);
  EXPECT_EQ(g.num_loops, 0);
  EXPECT_EQ(key_valences(g), (std::vector<int>{1, 1, 1, 3}));
  for (int k : g.key_nodes) {
    const ReebNode& n = g.nodes[k];
    if (n.kind == ReebNodeKind::minimum) {
      EXPECT_EQ(n.vertex, source);
    } else if (n.kind == ReebNodeKind::maximum) {
      EXPECT_GT(n.position.z(), 1.2);
      EXPECT_GT(std::abs(n.position.x()), 1.2);
    }
  }
}

TEST(ReebGraph, VertexRelabellingChangesNothing) {
  const Mesh m = test::two_horns(4);
  const Eigen::VectorXd f = test::height(m, test::near_z());
  const ReebGraph g = reeb_graph(m, f);
  for (unsigned seed : {1u, 2u, 3u}) {
    Eigen::VectorXd fp = f;
    const Mesh mp = test::permuted(m, fp, seed);
    const ReebGraph gp = reeb_graph(mp, fp);
    EXPECT_EQ(gp.nodes.size(), g.nodes.size());
    EXPECT_EQ(gp.arcs.size(), g.arcs.size());
    EXPECT_EQ(key_valences(gp), key_valences(g));
    ASSERT_EQ(gp.levels.size(), g.levels.size());
    for (size_t l = 0; l < g.levels.size(); ++l) {
      EXPECT_EQ(gp.levels[l].value, g.levels[l].value);
      ASSERT_EQ(gp.levels[l].curves.size(), g.levels[l].curves.size());
    }
    // Same key node positions (as a set).
    for (int k : g.key_nodes) {
      double best = 1e9;
      for (int kp : gp.key_nodes) best = std::min(best, (gp.nodes[kp].position - g.nodes[k].position).norm());
      EXPECT_LT(best, 1e-9);
    }
  }
}

TEST(ReebGraph, NaNComponentIsIgnored) {
  const Mesh a = test::icosphere(4, 1.0);
  const Mesh b =
      test::transformed(test::torus(2.0, 0.5, 32, 12), Eigen::Matrix3d::Identity(), Eigen::Vector3d(6, 0, 0));
  const Mesh m = test::merged(a, b);
  Eigen::VectorXd f = test::height(m, test::near_z());
  f.tail(b.num_vertices()).setConstant(std::nan(""));
  const ReebGraph g = reeb_graph(m, f);
  const ReebGraph alone = reeb_graph(a, test::height(a, test::near_z()));
  expect_consistent(g);
  EXPECT_EQ(g.nodes.size(), alone.nodes.size());
  EXPECT_EQ(g.num_loops, 0);
  EXPECT_EQ(g.num_components, 1);
  EXPECT_EQ(key_valences(g), (std::vector<int>{1, 1}));
  for (const ReebNode& n : g.nodes) EXPECT_LT(n.position.x(), 1.5);
}

TEST(ReebGraph, HandleInsideOneBandBecomesASelfLoop) {
  // A sphere with f = z in [-1, 1] and a separate small standing torus whose f spans less than one level
  // step: without critical levels, the whole torus lies inside one band and only its Euler characteristic
  // reveals the handle; with critical levels the loop is resolved through the bands.
  const Mesh sphere = test::icosphere(3, 1.0);
  const Mesh tor = test::transformed(test::standing_torus(32, 12), Eigen::Matrix3d::Identity() * 0.1,
                                     Eigen::Vector3d(5, 0, 0));
  const Mesh m = test::merged(sphere, tor);
  Eigen::VectorXd f = m.V().col(2);
  f.tail(tor.num_vertices()) = 0.001 * tor.V().col(2).array() + 0.0025;  // in (0, 0.005): inside one band
  ReebGraphOptions o;
  o.include_critical_levels = false;
  const ReebGraph hidden = reeb_graph(m, f, {}, {}, o);
  expect_consistent(hidden);
  EXPECT_EQ(hidden.num_components, 2);
  EXPECT_EQ(hidden.num_loops, 1);
  EXPECT_EQ(hidden.unresolved_loops, 1);
  EXPECT_EQ(count_kind(hidden, ReebNodeKind::junction), 1);

  std::vector<std::string> warnings;
  Reporter rep;
  rep.on_log = [&](LogLevel level, const std::string& s) {
    if (level == LogLevel::warning) warnings.push_back(s);
  };
  reeb_graph(m, f, {}, {}, o, rep);
  EXPECT_EQ(warnings.size(), 1u);

  const ReebGraph resolved = reeb_graph(m, f);
  expect_consistent(resolved);
  EXPECT_EQ(resolved.num_loops, 1);
  EXPECT_EQ(resolved.unresolved_loops, 0);
}

TEST(ReebGraph, AnyRangeOfValues) {
  // Scaling and shifting f changes no graph (levels are relative to the range).
  const Mesh m = test::standing_torus(48, 16);
  const Eigen::VectorXd z = m.V().col(2);
  const ReebGraph g = reeb_graph(m, z);
  const ReebGraph h = reeb_graph(m, (1e4 * z.array() + 3e5).matrix());
  EXPECT_EQ(h.nodes.size(), g.nodes.size());
  EXPECT_EQ(key_valences(h), key_valences(g));
  EXPECT_EQ(h.num_loops, 1);
  ASSERT_EQ(h.levels.size(), g.levels.size());
  EXPECT_EQ(g.levels.front().uniform_index >= 0 || g.levels.front().saddle_vertex >= 0, true);
  int uniform = 0;
  for (const ReebLevel& l : g.levels) uniform += l.uniform_index >= 0;
  EXPECT_EQ(uniform, 199);
}

TEST(ReebGraph, NonManifoldInputDoesNotBreak) {
  // Three triangles on one edge (a book of three pages) and a pinched vertex joining two cones.
  Eigen::MatrixX3d V(5, 3);
  V << 0, 0, 0, 0, 0, 1, 1, 0, 0.5, -1, 0.1, 0.5, 0, 1, 0.5;
  Eigen::MatrixX3i F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const Mesh book(V, F);
  const Eigen::VectorXd z = book.V().col(2);
  const std::vector<Isocurve> curves = level_set(book, z, 0.4);
  size_t faces = 0;
  for (const Isocurve& c : curves) faces += c.faces.size();
  EXPECT_EQ(faces, 3u);  // every segment is on some curve
  ReebGraphOptions o;
  o.num_levels = 10;
  const ReebGraph g = reeb_graph(book, z, {}, {}, o);
  expect_consistent(g);
  EXPECT_EQ(g.num_components, 1);
}

TEST(ReebGraph, RejectsBadInput) {
  const Mesh m = test::icosphere(2);
  const Eigen::VectorXd z = m.V().col(2);
  EXPECT_THROW(reeb_graph(m, Eigen::VectorXd::Zero(3)), InvalidInput);
  EXPECT_THROW(reeb_graph(m, z, Eigen::VectorXd::Zero(3)), InvalidInput);
  EXPECT_THROW(reeb_graph(m, z, {}, Eigen::VectorXd::Zero(3)), InvalidInput);
  ReebGraphOptions o;
  o.num_levels = 1;
  EXPECT_THROW(reeb_graph(m, z, {}, {}, o), InvalidInput);
  std::string why;
  EXPECT_FALSE(o.is_valid(&why));
  EXPECT_NE(why.find("num_levels"), std::string::npos);
  EXPECT_THROW(reeb_graph(m, Eigen::VectorXd::Constant(m.num_vertices(), 0.5)), InvalidInput);
  EXPECT_THROW(reeb_graph(m, Eigen::VectorXd::Constant(m.num_vertices(), std::nan(""))), InvalidInput);
}

}  // namespace
}  // namespace hskel
