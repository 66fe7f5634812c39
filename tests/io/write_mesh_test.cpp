// Tests of write_mesh(), write_points_ply() and read_ply_vertex_properties(): per-vertex fields round trip
// exactly (binary) or to 1e-12 (ascii), the files are what their headers say, and failures are typed.
#include "hskel/io/write_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"
#include "hskel/io/read_ply_vertex_properties.h"
#include "test_support.h"

namespace hskel {
namespace {

using test::TempDir;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string header_of(const std::string& path) {
  const std::string bytes = read_bytes(path);
  return bytes.substr(0, bytes.find("end_header\n") + 11);
}

// Two smooth fields and one with extreme values, to check that nothing is rounded or clamped.
std::map<std::string, Eigen::VectorXd> fields_for(const Mesh& mesh) {
  const int n = mesh.num_vertices();
  Eigen::VectorXd height = mesh.V().col(2);
  Eigen::VectorXd wave(n), extreme(n);
  for (int v = 0; v < n; ++v) {
    wave[v] = std::sin(3.0 * mesh.V()(v, 0)) * std::exp(mesh.V()(v, 1)) / 3.0;
    extreme[v] = (v % 4 == 0) ? 1e300 : (v % 4 == 1) ? -1e-300 : (v % 4 == 2) ? 0.1 : -0.0;
  }
  return {{"height", height}, {"wave_1", wave}, {"_extreme", extreme}};
}

TEST(WriteMesh, PlyBinaryFieldsRoundTripExactly) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  const auto fields = fields_for(sphere);
  write_mesh(dir.file("fields.ply"), sphere, fields);
  const std::string header = header_of(dir.file("fields.ply"));
  EXPECT_NE(header.find("format binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_NE(header.find("element vertex 162\nproperty double x\nproperty double y\nproperty double z\n"
                        "property double _extreme\nproperty double height\nproperty double wave_1\n"
                        "element face 320\nproperty list uchar int vertex_indices\n"),
            std::string::npos)
      << header;
  // Header, then 162 x 6 doubles and 320 x (1 + 3 x 4) bytes.
  EXPECT_EQ(read_bytes(dir.file("fields.ply")).size(), header.size() + 162 * 6 * 8 + 320 * 13);

  const auto back = read_ply_vertex_properties(dir.file("fields.ply"));
  ASSERT_EQ(back.size(), 6u);
  for (const auto& [name, values] : fields) {
    ASSERT_EQ(back.count(name), 1u) << name;
    EXPECT_EQ(back.at(name), values) << name;
  }
  EXPECT_EQ(back.at("x"), sphere.V().col(0));
  EXPECT_TRUE(std::signbit(back.at("_extreme")[3]));  // -0.0 survives
  // The mesh reader ignores the extra properties.
  const Mesh mesh = read_mesh(dir.file("fields.ply"));
  EXPECT_EQ(mesh.V(), sphere.V());
  EXPECT_EQ(mesh.F(), sphere.F());
}

TEST(WriteMesh, PlyAsciiFieldsRoundTrip) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  const auto fields = fields_for(sphere);
  WriteMeshOptions ascii;
  ascii.ply_binary = false;
  write_mesh(dir.file("fields.ply"), sphere, fields, ascii);
  EXPECT_NE(header_of(dir.file("fields.ply")).find("format ascii 1.0\n"), std::string::npos);
  const auto back = read_ply_vertex_properties(dir.file("fields.ply"));
  for (const auto& [name, values] : fields) {
    ASSERT_EQ(back.count(name), 1u) << name;
    ASSERT_EQ(back.at(name).size(), values.size());
    for (int v = 0; v < values.size(); ++v)
      EXPECT_LE(std::abs(back.at(name)[v] - values[v]), 1e-12 * std::max(1.0, std::abs(values[v])))
          << name << " " << v;
  }
  const Mesh mesh = read_mesh(dir.file("fields.ply"));
  EXPECT_EQ(mesh.F(), sphere.F());
  EXPECT_LE((mesh.V() - sphere.V()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(WriteMesh, PointsPly) {
  TempDir dir("hskel-io");
  Eigen::MatrixX3d points(5, 3);
  points << 0, 0, 0, 1, 2, 3, -1e-3, 4e5, 7, 0.1, 0.2, 0.3, 1, 1, 1;
  Eigen::VectorXd radius(5);
  radius << 1, 2, 3, 4, 5;
  for (bool binary : {true, false}) {
    WriteMeshOptions options;
    options.ply_binary = binary;
    const std::string path = dir.file(binary ? "points_b.ply" : "points_a.ply");
    write_points_ply(path, points, {{"radius", radius}}, options);
    const std::string header = header_of(path);
    EXPECT_EQ(header.find("element face"), std::string::npos);
    const auto back = read_ply_vertex_properties(path);
    EXPECT_EQ(back.at("x"), points.col(0));
    EXPECT_EQ(back.at("y"), points.col(1));
    EXPECT_EQ(back.at("z"), points.col(2));
    EXPECT_EQ(back.at("radius"), radius);
    EXPECT_THROW(read_mesh(path), IoError);  // a point set holds no triangles
  }
}

TEST(WriteMesh, ObjIgnoresFieldsAndIsOneBased) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(0);
  write_mesh(dir.file("ico.obj"), sphere, fields_for(sphere));
  const std::string text = read_bytes(dir.file("ico.obj"));
  EXPECT_NE(text.find("\nf 1 12 6\n"), std::string::npos);
  EXPECT_EQ(text.find("height"), std::string::npos);
  const Mesh back = read_mesh(dir.file("ico.obj"));
  EXPECT_EQ(back.V(), sphere.V());  // %.17g is exact
  EXPECT_EQ(back.F(), sphere.F());
}

TEST(WriteMesh, InvalidFieldsAreInvalidInput) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(1);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(sphere.num_vertices());
  EXPECT_THROW(write_mesh(dir.file("a.ply"), sphere, {{"short", Eigen::VectorXd::Zero(3)}}), InvalidInput);
  EXPECT_THROW(write_mesh(dir.file("a.ply"), sphere, {{"two words", ok}}), InvalidInput);
  EXPECT_THROW(write_mesh(dir.file("a.ply"), sphere, {{"", ok}}), InvalidInput);
  EXPECT_THROW(write_mesh(dir.file("a.ply"), sphere, {{"1st", ok}}), InvalidInput);
  EXPECT_THROW(write_mesh(dir.file("a.ply"), sphere, {{"x", ok}}), InvalidInput);
  EXPECT_THROW(write_points_ply(dir.file("p.ply"), sphere.V(), {{"short", Eigen::VectorXd::Zero(3)}}),
               InvalidInput);
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.ply")));
  EXPECT_NO_THROW(write_mesh(dir.file("a.ply"), sphere, {{"ok_name", ok}}));
}

TEST(WriteMesh, WriteFailuresAreIoError) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(1);
  EXPECT_THROW(write_mesh(dir.file("missing/dir/a.ply"), sphere), IoError);
  EXPECT_THROW(write_mesh(dir.file("missing/dir/a.obj"), sphere), IoError);
  EXPECT_THROW(write_mesh(dir.file("a.stl"), sphere), IoError);
  EXPECT_THROW(write_mesh(dir.file("noextension"), sphere), IoError);
  EXPECT_THROW(write_points_ply(dir.file("p.obj"), sphere.V()), IoError);
  std::filesystem::create_directories(dir.file("taken.ply"));
  EXPECT_THROW(write_mesh(dir.file("taken.ply"), sphere), IoError);
  try {
    write_mesh(dir.file("missing/a.ply"), sphere);
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.file("missing/a.ply")), std::string::npos) << e.what();
  }
}

TEST(ReadPlyProperties, FailuresAreIoError) {
  TempDir dir("hskel-io");
  EXPECT_THROW(read_ply_vertex_properties(dir.file("none.ply")), IoError);
  write_mesh(dir.file("s.ply"), test::icosphere(1));
  const std::string bytes = read_bytes(dir.file("s.ply"));
  std::ofstream(dir.file("half.ply"), std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  EXPECT_THROW(read_ply_vertex_properties(dir.file("half.ply")), IoError);
  std::ofstream(dir.file("text.ply"), std::ios::binary) << "hello\n";
  EXPECT_THROW(read_ply_vertex_properties(dir.file("text.ply")), IoError);
}

}  // namespace
}  // namespace hskel
