// retrieve() on a small labelled collection (four generated objects, each meshed twice): every descriptor
// under every distance is scored, the default distance first; the report's text forms; failure paths.
#include "hskel/signature/retrieve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "hskel/core/error.h"
#include "signature/signature_shapes.h"
#include "test_support.h"

namespace hskel {
namespace {

struct Collection {
  std::vector<Mesh> meshes;
  std::vector<std::string> names, classes;
};

const Collection& collection() {
  static const Collection c = [] {
    Collection out;
    for (const auto& name : test::shape_names())
      for (int k = 0; k < 2; ++k) {
        out.meshes.push_back(test::implicit_shape(name, k == 0 ? 0.035 : 0.042, {0.3 * k, 0.5 * k, 0.1 * k}));
        out.names.push_back(name + "-" + std::to_string(k));
        out.classes.push_back(name);
      }
    return out;
  }();
  return c;
}

const RetrievalReport& report() {
  static const RetrievalReport r = [] {
    RetrievalOptions o;
    o.distance = HistogramDistance::emd;
    return retrieve(collection().meshes, collection().names, collection().classes, o);
  }();
  return r;
}

TEST(Retrieve, EveryDescriptorUnderEveryDistanceTheDefaultFirst) {
  const RetrievalReport& r = report();
  ASSERT_EQ(r.signatures.size(), 8u);
  ASSERT_EQ(r.rows.size(), all_descriptors().size() * all_histogram_distances().size());
  for (size_t k = 0; k < all_descriptors().size(); ++k) EXPECT_EQ(r.rows[k].distance, HistogramDistance::emd);
  for (Descriptor d : all_descriptors())
    for (HistogramDistance h : all_histogram_distances()) {
      const RetrievalRow& row = find_row(r, d, h);
      EXPECT_EQ(row.scores.queries, 8);
      EXPECT_GE(row.scores.nearest_neighbour, 0.0);
      EXPECT_LE(row.scores.nearest_neighbour, 1.0);
    }
  // Four objects this different are told apart by the conformal factor and by NL.
  EXPECT_DOUBLE_EQ(find_row(r, Descriptor::cf, HistogramDistance::l1).scores.nearest_neighbour, 1.0);
  EXPECT_DOUBLE_EQ(find_row(r, Descriptor::nl, HistogramDistance::l1).scores.nearest_neighbour, 1.0);
}

TEST(Retrieve, TextForms) {
  const RetrievalReport& r = report();
  const std::string md = retrieval_markdown(r);
  EXPECT_NE(md.find("| descriptor | distance | NN | FT | ST | E | DCG |"), std::string::npos);
  EXPECT_NE(md.find("| **NL(CF)** | emd |"), std::string::npos);
  EXPECT_NE(md.find("8 shapes in 4 classes"), std::string::npos);
  const auto j = nlohmann::json::parse(retrieval_json(r));
  EXPECT_EQ(j["format"], "hskel-retrieval");
  EXPECT_EQ(j["default_distance"], "emd");
  EXPECT_EQ(j["shapes"].size(), 8u);
  EXPECT_EQ(j["rows"].size(), r.rows.size());
  EXPECT_EQ(j["rows"][0]["per_query"]["dcg"].size(), 8u);
  const std::string table = precision_recall_table(r);
  EXPECT_EQ(table.rfind("# recall NL IGC NL+IGC CF NL(CF) IGC(CF)\n", 0), 0u);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 21);
  const std::string gp = precision_recall_gnuplot(r, "pr.dat", "pr.png");
  EXPECT_NE(gp.find("set output 'pr.png'"), std::string::npos);
  EXPECT_NE(gp.find("'pr.dat' using 1:7"), std::string::npos);
}

TEST(Retrieve, FailurePaths) {
  const Collection& c = collection();
  EXPECT_THROW(retrieve(c.meshes, {"a"}, c.classes), InvalidInput);
  EXPECT_THROW(retrieve({c.meshes[0]}, {"a"}, {"x"}), InvalidInput);
  RetrievalOptions o;
  o.threads = -1;
  EXPECT_THROW(retrieve(c.meshes, c.names, c.classes, o), InvalidInput);
  EXPECT_THROW(find_row(RetrievalReport{}, Descriptor::nl, HistogramDistance::l1), InvalidInput);
}

}  // namespace
}  // namespace hskel
