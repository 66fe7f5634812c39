// The labelled retrieval collection: its classes and sizes from ../shared/data (skipped without it), and the
// per-shape remeshing request (the target edge length from the area and the face count, the jitter from the
// seed, the holes closed).
#include "hskel/eval/retrieval_set.h"

#include <gtest/gtest.h>

#include <map>

#include "hskel/core/error.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(RetrievalSet, ClassesOfTheSharedData) {
  HSKEL_REQUIRE_SHARED(data, "SOURCES.md");
  const std::string dir = data.substr(0, data.size() - std::string("SOURCES.md").size());
  const auto shapes = load_retrieval_set(dir);
  std::map<std::string, int> size;
  for (const auto& s : shapes) ++size[s.label];
  const std::map<std::string, int> expected{{"horse", 23}, {"cat", 10},         {"lion", 6},
                                            {"crane", 8},  {"samba", 8},        {"wolf", 7},
                                            {"cow", 3},    {"cheburashka", 12}, {"fox", 8}};
  EXPECT_EQ(size, expected);
  EXPECT_EQ(shapes.front().name, "horse-00");
  EXPECT_EQ(shapes[11].name, "horse-11");  // the first gallop frame
  RetrievalSetOptions o;
  o.gallop_is_horse = false;
  o.primitives = true;
  std::map<std::string, int> other;
  for (const auto& s : load_retrieval_set(dir, o)) ++other[s.label];
  EXPECT_EQ(other["horse"], 11);
  EXPECT_EQ(other["horse-gallop"], 12);
  EXPECT_EQ(other["cylinder"], 9);
  EXPECT_EQ(other["cube"], 6);
}

TEST(RetrievalSet, RemeshingRequestsAJitteredEdgeFromASeed) {
  std::vector<LabelledShape> shapes(6);
  for (size_t i = 0; i < shapes.size(); ++i) {
    shapes[i].name = "s" + std::to_string(i);
    shapes[i].label = i < 3 ? "a" : "b";
    shapes[i].mesh = test::icosphere(3, 1.0 + i);
  }
  RetrievalSetOptions o;
  o.faces = 5000;
  o.edge_jitter = 0.2;
  std::vector<double> edges;
  std::vector<bool> filled;
  auto hook = [&](const Mesh& m, double edge, bool fill) {
    edges.push_back(edge);
    filled.push_back(fill);
    return m;
  };
  const auto out = remesh_retrieval_set(shapes, hook, o);
  ASSERT_EQ(out.size(), shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i) {
    const double base = 1.08 * std::sqrt(4.0 * shapes[i].mesh.area() / (std::sqrt(3.0) * 5000));
    EXPECT_GE(edges[i], 0.8 * base - 1e-12);
    EXPECT_LE(edges[i], 1.2 * base + 1e-12);
    EXPECT_TRUE(filled[i]);
    EXPECT_EQ(out[i].name, shapes[i].name);
  }
  const std::vector<double> first = edges;
  edges.clear();
  remesh_retrieval_set(shapes, hook, o);
  EXPECT_EQ(edges, first);  // the seed fixes the jitter
  o.seed = 2;
  edges.clear();
  remesh_retrieval_set(shapes, hook, o);
  EXPECT_NE(edges, first);
  EXPECT_EQ(retrieval_labels(out).substr(0, 9), "s0.obj a\n");
  auto failing = [](const Mesh&, double, bool) -> Mesh { throw SolverFailure("no"); };
  EXPECT_THROW(remesh_retrieval_set(shapes, failing, o), InvalidInput);
  o.faces = 10;
  EXPECT_THROW(remesh_retrieval_set(shapes, hook, o), InvalidInput);
}

}  // namespace
}  // namespace hskel
