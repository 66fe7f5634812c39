// The signature files of `hskel signature`: the JSON holds every field documented in
// docs/signature-format.md, the CSV one row per shape, descriptor and bin.
#include "hskel/io/write_signatures.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hskel/core/error.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(WriteSignatures, JsonAndCsv) {
  ShapeSignatureOptions o;
  o.isocurves.levels = 8;
  o.cf_bins = 5;
  const ShapeSignature s = shape_signature(test::icosphere(3), o);
  const std::vector<std::string> names{"a.obj", "b, c.obj"};
  const auto j = nlohmann::json::parse(signatures_json(names, {s, s}, o));
  EXPECT_EQ(j["format"], "hskel-signature");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["options"]["levels"], 8);
  EXPECT_EQ(j["options"]["constraints"], "diameter");
  ASSERT_EQ(j["shapes"].size(), 2u);
  const auto& a = j["shapes"][0];
  EXPECT_EQ(a["name"], "a.obj");
  for (const char* key :
       {"vertices", "faces", "area", "dropped_components", "constraints", "source", "source_reason",
        "extremities", "length_scale", "seconds", "isovalues", "nl", "igc", "conformal_factor"})
    EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_EQ(a["nl"].size(), 8u);
  EXPECT_EQ(a["conformal_factor"]["histogram"].size(), 5u);
  EXPECT_DOUBLE_EQ(a["conformal_factor"]["bin_centres"][2].get<double>(), 0.0);
  const std::string csv = signatures_csv(names, {s, s});
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "name,descriptor,bin,x,value");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 2 * (4 * 8 + 5));  // NL, IGC, NL(CF), IGC(CF) at 8 levels, CF in 5 bins
  EXPECT_NE(csv.find("\"b, c.obj\",CF,0,"), std::string::npos);
  EXPECT_THROW(signatures_json({"a"}, {s, s}, o), InvalidInput);
}

TEST(WriteSignatures, FilesAndAnUnwritablePath) {
  const ShapeSignature s = shape_signature(test::icosphere(2));
  const test::TempDir dir("hskel-signatures");
  write_signatures(dir.file("s.json"), dir.file("s.csv"), {"x"}, {s}, {});
  EXPECT_TRUE(std::ifstream(dir.file("s.json")).good());
  EXPECT_TRUE(std::ifstream(dir.file("s.csv")).good());
  EXPECT_THROW(write_signatures(dir.file("no/such/s.json"), dir.file("s.csv"), {"x"}, {s}, {}), IoError);
}

}  // namespace
}  // namespace hskel
