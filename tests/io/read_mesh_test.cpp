// Tests of read_mesh() and clean_mesh(): round trips through write_mesh(), each reader on small files
// generated here, the clean-up repairs, every reader's failure paths (truncated, empty, garbage, NaN, no
// triangles) and the shared data sets.
#include "hskel/io/read_mesh.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/io/clean_mesh.h"
#include "hskel/io/write_mesh.h"
#include "test_support.h"

namespace hskel {
namespace {

using test::TempDir;

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

void put_u32(std::string* s, uint32_t v) {
  for (int k = 0; k < 4; ++k) s->push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
void put_f32(std::string* s, float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  put_u32(s, u);
}

// Unindexed OBJ: three fresh `v` lines per triangle.
std::string obj_soup(const Mesh& m) {
  std::string s;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto p = m.V().row(m.F()(f, k));
      s += "v " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
    }
  for (int f = 0; f < m.num_faces(); ++f)
    s += "f " + std::to_string(3 * f + 1) + " " + std::to_string(3 * f + 2) + " " +
         std::to_string(3 * f + 3) + "\n";
  return s;
}

std::string stl_binary(const Mesh& m) {
  std::string s(80, ' ');
  s.replace(0, 10, "solid blob");  // some exporters do start binary headers with "solid"
  put_u32(&s, static_cast<uint32_t>(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) put_f32(&s, 0.0f);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) put_f32(&s, static_cast<float>(m.V()(m.F()(f, c), k)));
    s += std::string(2, '\0');
  }
  return s;
}

std::string stl_ascii(const Mesh& m) {
  std::string s = "solid sphere\n";
  for (int f = 0; f < m.num_faces(); ++f) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      const auto p = m.V().row(m.F()(f, c));
      s += "      vertex " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid sphere\n";
}

std::string off_text(const Mesh& m) {
  std::string s =
      "OFF\n# generated\n" + std::to_string(m.num_vertices()) + " " + std::to_string(m.num_faces()) + " 0\n";
  for (int v = 0; v < m.num_vertices(); ++v)
    s += num(m.V()(v, 0)) + " " + num(m.V()(v, 1)) + " " + num(m.V()(v, 2)) + "\n";
  for (int f = 0; f < m.num_faces(); ++f)
    s += "3 " + std::to_string(m.F()(f, 0)) + " " + std::to_string(m.F()(f, 1)) + " " +
         std::to_string(m.F()(f, 2)) + "\n";
  return s;
}

// A GLB with one node holding `node_extra` (e.g. a transform), one primitive of `mode`, float positions and
// uint32 indices (none when `indexed` is false, in which case F is expanded into a soup).
std::string glb(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, bool indexed = true, int mode = 4,
                const std::string& node_extra = "") {
  std::string bin;
  int nv = 0;
  if (indexed) {
    for (int v = 0; v < V.rows(); ++v)
      for (int k = 0; k < 3; ++k) put_f32(&bin, static_cast<float>(V(v, k)));
    nv = static_cast<int>(V.rows());
  } else {
    for (int f = 0; f < F.rows(); ++f)
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) put_f32(&bin, static_cast<float>(V(F(f, c), k)));
    nv = static_cast<int>(3 * F.rows());
  }
  const size_t position_bytes = bin.size();
  if (indexed)
    for (int f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) put_u32(&bin, static_cast<uint32_t>(F(f, k)));
  const size_t index_bytes = bin.size() - position_bytes;
  std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)";
  json += R"("nodes":[{"mesh":0)" + node_extra + "}],";
  json += R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},)" +
          std::string(indexed ? R"("indices":1,)" : "") + R"("mode":)" + std::to_string(mode) + "}]}],";
  json += R"("buffers":[{"byteLength":)" + std::to_string(bin.size()) + "}],";
  json += R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" + std::to_string(position_bytes) + "}";
  if (indexed)
    json += R"(,{"buffer":0,"byteOffset":)" + std::to_string(position_bytes) + R"(,"byteLength":)" +
            std::to_string(index_bytes) + "}";
  json += "],";
  json += R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(nv) +
          R"(,"type":"VEC3"})";
  if (indexed)
    json += R"(,{"bufferView":1,"componentType":5125,"count":)" + std::to_string(3 * F.rows()) +
            R"(,"type":"SCALAR"})";
  json += "]}";
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF";
  put_u32(&out, 2);
  put_u32(&out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put_u32(&out, static_cast<uint32_t>(json.size()));
  out += "JSON" + json;
  put_u32(&out, static_cast<uint32_t>(bin.size()));
  out += std::string("BIN\0", 4) + bin;
  return out;
}

// COLLADA with one node whose <matrix> translates by (tx, 0, 0); Assimp splits its vertices per corner.
std::string dae(const Mesh& m, double tx = 0.0) {
  std::string pos, idx;
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int k = 0; k < 3; ++k) pos += num(m.V()(v, k)) + " ";
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) idx += std::to_string(m.F()(f, k)) + " ";
  const std::string nv = std::to_string(m.num_vertices()), nf = std::to_string(m.num_faces());
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="g" name="g"><mesh>
      <source id="g-pos">
        <float_array id="g-pos-array" count=")" +
         std::to_string(3 * m.num_vertices()) + R"(">)" + pos + R"(</float_array>
        <technique_common><accessor count=")" +
         nv + R"(" source="#g-pos-array" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="g-vtx"><input semantic="POSITION" source="#g-pos"/></vertices>
      <triangles count=")" +
         nf + R"("><input offset="0" semantic="VERTEX" source="#g-vtx"/><p>)" + idx + R"(</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="s" name="s">
      <node id="n" name="n" type="NODE">
        <matrix sid="matrix">1 0 0 )" +
         num(tx) + R"( 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
        <instance_geometry url="#g"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

// ASCII FBX 7.4 with one model translated by (tx, 0, 0). `first_coordinate` replaces the first coordinate
// (to inject "nan").
std::string fbx(const Mesh& m, double tx = 0.0, const std::string& first_coordinate = "") {
  std::string pos, idx;
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int k = 0; k < 3; ++k) {
      if (!pos.empty()) pos += ",";
      pos += (v == 0 && k == 0 && !first_coordinate.empty()) ? first_coordinate : num(m.V()(v, k));
    }
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      if (!idx.empty()) idx += ",";
      // The last index of each polygon is stored as -(i + 1).
      idx += std::to_string(k == 2 ? -m.F()(f, k) - 1 : m.F()(f, k));
    }
  return "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n\tFBXVersion: 7400\n}\n"
         "Objects:  {\n\tGeometry: 100, \"Geometry::g\", \"Mesh\" {\n\t\tVertices: *" +
         std::to_string(3 * m.num_vertices()) + " {\n\t\t\ta: " + pos + "\n\t\t}\n\t\tPolygonVertexIndex: *" +
         std::to_string(3 * m.num_faces()) + " {\n\t\t\ta: " + idx +
         "\n\t\t}\n\t\tGeometryVersion: 124\n\t}\n\tModel: 200, \"Model::g\", \"Mesh\" {\n\t\tVersion: 232\n"
         "\t\tProperties70:  {\n\t\t\tP: \"Lcl Translation\", \"Lcl Translation\", \"\", \"A\", " +
         num(tx) + ", 0, 0\n\t\t}\n\t}\n}\nConnections:  {\n\tC: \"OO\", 200, 0\n\tC: \"OO\", 100, 200\n}\n";
}

std::string garbage(size_t n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

// Calls read_mesh expecting IoError; checks that the message names the file and contains `needle`.
void expect_io_error(const std::string& path, const std::string& needle = "") {
  try {
    read_mesh(path);
    ADD_FAILURE() << "no IoError for " << path;
  } catch (const IoError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << "expected '" << needle << "' in: " << message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type for " << path << ": " << e.what();
  }
}

// Max over vertices of |V - W| for equally numbered meshes.
double max_difference(const Eigen::MatrixX3d& V, const Eigen::MatrixX3d& W) {
  return (V - W).cwiseAbs().maxCoeff();
}

// The largest distance from a vertex of `mesh` to its closest vertex in `reference`.
double max_distance_to_vertices(const Eigen::MatrixX3d& V, const Eigen::MatrixX3d& reference) {
  double worst = 0.0;
  for (int i = 0; i < V.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < reference.rows(); ++j) best = std::min(best, (V.row(i) - reference.row(j)).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

struct CapturedLog {
  std::vector<std::string> warnings;
  Reporter reporter;
  CapturedLog() {
    reporter.on_log = [this](LogLevel level, const std::string& m) {
      if (level == LogLevel::warning) warnings.push_back(m);
    };
  }
  bool contains(const std::string& needle) const {
    for (const auto& w : warnings)
      if (w.find(needle) != std::string::npos) return true;
    return false;
  }
};

// True when read_mesh() had to read glTF through Assimp because tinygltf is shadowed (see
// ReadMesh.GltfGoesThroughTinygltf); Assimp silently drops faces with bad indices, so the tests of that
// validation only apply to the tinygltf path.
bool gltf_falls_back_to_assimp() {
  static const bool fallback = [] {
    TempDir dir("hskel-io");
    const Mesh sphere = test::icosphere(0);
    write_bytes(dir.file("probe.glb"), glb(sphere.V(), sphere.F()));
    CapturedLog log;
    read_mesh(dir.file("probe.glb"), {}, log.reporter);
    return log.contains("read through Assimp");
  }();
  return fallback;
}

// ---------------------------------------------------------------------------------------------------------
// Round trips through write_mesh.

TEST(ReadMesh, ObjRoundTripKeepsVerticesAndFaces) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_mesh(dir.file("sphere.obj"), sphere);
  const Mesh back = read_mesh(dir.file("sphere.obj"));
  ASSERT_EQ(back.num_vertices(), sphere.num_vertices());
  ASSERT_EQ(back.F(), sphere.F());
  EXPECT_LE(max_difference(back.V(), sphere.V()), 1e-12);
}

TEST(ReadMesh, PlyBinaryRoundTripIsExact) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_mesh(dir.file("sphere.ply"), sphere);
  const Mesh back = read_mesh(dir.file("sphere.ply"));
  EXPECT_EQ(back.V(), sphere.V());
  EXPECT_EQ(back.F(), sphere.F());
}

TEST(ReadMesh, PlyAsciiRoundTrip) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  WriteMeshOptions ascii;
  ascii.ply_binary = false;
  write_mesh(dir.file("sphere.ply"), sphere, {}, ascii);
  EXPECT_EQ(read_bytes(dir.file("sphere.ply")).rfind("ply\nformat ascii 1.0\n", 0), 0u);
  const Mesh back = read_mesh(dir.file("sphere.ply"));
  ASSERT_EQ(back.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(back.F(), sphere.F());
  EXPECT_LE(max_difference(back.V(), sphere.V()), 1e-12);
}

TEST(ReadMesh, UppercaseExtensionIsAccepted) {
  TempDir dir("hskel-io");
  write_mesh(dir.file("SPHERE.PLY"), test::icosphere(1));
  EXPECT_EQ(read_mesh(dir.file("SPHERE.PLY")).num_vertices(), 42);
}

// ---------------------------------------------------------------------------------------------------------
// OBJ features.

TEST(ReadMesh, ObjPolygonsSlashesNegativeIndicesAndIgnoredStatements) {
  TempDir dir("hskel-io");
  // A unit cube: quads given with v/vt/vn, v//vn and negative (relative) indices, plus groups, materials,
  // vertex colours and comments.
  const std::string text =
      "# cube\nmtllib cube.mtl\no cube\n"
      "v 0 0 0\nv 1 0 0 0.5 0.5 0.5\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1  # trailing "
      "comment\n"
      "vt 0 0\nvn 0 0 1\ng side\nusemtl red\ns off\n"
      "f 1/1/1 4/1/1 3/1/1 2/1/1\n"
      "f 5//1 6//1 7//1 8//1\n"
      "f -8 -7 -3 -4\n"  // 1 2 6 5
      "f 2 3 7 6\n"
      "f 3/1 4/1 8/1 7/1\n"
      "f 4 1 5 8\n";
  write_bytes(dir.file("cube.obj"), text);
  CapturedLog log;
  const Mesh cube = read_mesh(dir.file("cube.obj"), {}, log.reporter);
  EXPECT_EQ(cube.num_vertices(), 8);
  EXPECT_EQ(cube.num_faces(), 12);
  EXPECT_EQ(cube.report().boundary_loops, 0);
  EXPECT_EQ(cube.report().euler_characteristic, 2);
  EXPECT_NEAR(cube.area(), 6.0, 1e-12);
  EXPECT_TRUE(log.contains("cube.obj: triangulated 6 polygon(s)"));
  EXPECT_EQ(cube.V().row(1), Eigen::RowVector3d(1, 0, 0));  // colour columns ignored
}

TEST(ReadMesh, ObjNormalIndicesDoNotSplitVertices) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(1);
  std::string text;
  for (int v = 0; v < sphere.num_vertices(); ++v)
    text += "v " + num(sphere.V()(v, 0)) + " " + num(sphere.V()(v, 1)) + " " + num(sphere.V()(v, 2)) + "\n";
  // One distinct normal per face corner: a reader that keys vertices on (v, vn) would split every vertex.
  for (int c = 0; c < 3 * sphere.num_faces(); ++c) text += "vn 0 0 1\n";
  for (int f = 0; f < sphere.num_faces(); ++f) {
    text += "f";
    for (int k = 0; k < 3; ++k)
      text += " " + std::to_string(sphere.F()(f, k) + 1) + "//" + std::to_string(3 * f + k + 1);
    text += "\n";
  }
  write_bytes(dir.file("normals.obj"), text);
  const Mesh back = read_mesh(dir.file("normals.obj"));
  EXPECT_EQ(back.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(back.F(), sphere.F());
}

TEST(ReadMesh, ObjTriangleSoupIsWelded) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_bytes(dir.file("soup.obj"), obj_soup(sphere));
  CapturedLog log;
  const Mesh back = read_mesh(dir.file("soup.obj"), {}, log.reporter);
  EXPECT_EQ(back.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(back.num_faces(), sphere.num_faces());
  EXPECT_EQ(back.report().boundary_loops, 0);
  EXPECT_EQ(back.report().components, 1);
  EXPECT_TRUE(log.contains("soup.obj: welded 798 vertex(es)"))
      << (log.warnings.empty() ? "" : log.warnings[0]);
}

TEST(ReadMesh, ReportsMeshProblemsAsWarnings) {
  TempDir dir("hskel-io");
  write_mesh(dir.file("tube.obj"), test::open_cylinder(1.0, 2.0, 16, 4));
  CapturedLog log;
  const Mesh tube = read_mesh(dir.file("tube.obj"), {}, log.reporter);
  EXPECT_EQ(tube.report().boundary_loops, 2);
  EXPECT_TRUE(log.contains("tube.obj: 2 boundary loop(s)"));
}

// ---------------------------------------------------------------------------------------------------------
// OFF, STL, PLY variants.

TEST(ReadMesh, OffWithCommentsQuadsAndColours) {
  TempDir dir("hskel-io");
  write_bytes(dir.file("square.off"),
              "COFF\n# two squares sharing an edge\n\n6 2 0\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n"
              "1 1 0 255 0 0 255\n0 1 0 255 0 0 255\n2 0 0 0 0 0 255\n2 1 0 0 0 0 255\n"
              "4 0 1 2 3\n4 1 4 5 2 0.5 0.5 0.5\n");
  const Mesh m = read_mesh(dir.file("square.off"));
  EXPECT_EQ(m.num_vertices(), 6);
  EXPECT_EQ(m.num_faces(), 4);
  EXPECT_NEAR(m.area(), 2.0, 1e-12);
  EXPECT_EQ(m.report().boundary_loops, 1);
}

TEST(ReadMesh, OffRoundTrip) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_bytes(dir.file("sphere.off"), off_text(sphere));
  const Mesh back = read_mesh(dir.file("sphere.off"));
  EXPECT_EQ(back.F(), sphere.F());
  EXPECT_EQ(back.V(), sphere.V());  // %.17g and a correctly rounded parser: exact
}

TEST(ReadMesh, StlBinaryIsWeldedToTheSphere) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_bytes(dir.file("sphere.stl"), stl_binary(sphere));  // header starts with "solid": still binary
  const Mesh back = read_mesh(dir.file("sphere.stl"));
  EXPECT_EQ(back.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(back.num_faces(), sphere.num_faces());
  EXPECT_EQ(back.report().boundary_loops, 0);
  EXPECT_LE(max_distance_to_vertices(back.V(), sphere.V()), 1e-7);  // float32 storage
}

TEST(ReadMesh, StlAsciiIsWeldedToTheSphere) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_bytes(dir.file("sphere.stl"), stl_ascii(sphere));
  const Mesh back = read_mesh(dir.file("sphere.stl"));
  EXPECT_EQ(back.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(back.num_faces(), sphere.num_faces());
  EXPECT_LE(max_distance_to_vertices(back.V(), sphere.V()), 1e-15);
}

TEST(ReadMesh, PlyBigEndianWithExtraPropertiesAndElements) {
  TempDir dir("hskel-io");
  // A quad as float vertices with colour, a ushort-indexed face with an extra flag, an extra element.
  std::string s =
      "ply\nformat binary_big_endian 1.0\ncomment made by hand\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nproperty uchar red\nelement face 1\nproperty uchar flag\n"
      "property list uchar ushort vertex_indices\nelement edge 1\nproperty int vertex1\nproperty int "
      "vertex2\n"
      "end_header\n";
  auto be_f32 = [&](float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((u >> (8 * k)) & 0xff));
  };
  const float xyz[4][3] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  for (const auto& p : xyz) {
    for (float c : p) be_f32(c);
    s.push_back('\x7f');
  }
  s.push_back('\x01');
  s.push_back('\x04');
  for (int i : {0, 1, 2, 3}) {
    s.push_back('\0');
    s.push_back(static_cast<char>(i));
  }
  s += std::string("\0\0\0\0\0\0\0\1", 8);
  write_bytes(dir.file("quad.ply"), s);
  const Mesh m = read_mesh(dir.file("quad.ply"));
  EXPECT_EQ(m.num_vertices(), 4);
  EXPECT_EQ(m.num_faces(), 2);
  EXPECT_NEAR(m.area(), 2.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------------------
// glTF.

TEST(ReadMesh, GlbAppliesNodeTransforms) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_bytes(dir.file("sphere.glb"), glb(sphere.V(), sphere.F()));
  const Mesh plain = read_mesh(dir.file("sphere.glb"));
  EXPECT_EQ(plain.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(plain.F(), sphere.F());
  EXPECT_LE(max_difference(plain.V(), sphere.V()), 1e-7);

  // Translation, a 90 degree rotation about z and scale 2: x' = R (2 x) + t.
  const double h = std::sqrt(0.5);
  write_bytes(dir.file("moved.glb"), glb(sphere.V(), sphere.F(), true, 4,
                                         R"(,"translation":[10,0,0],"rotation":[0,0,)" + num(h) + "," +
                                             num(h) + R"(],"scale":[2,2,2])"));
  const Mesh moved = read_mesh(dir.file("moved.glb"));
  Eigen::MatrixX3d expected(sphere.num_vertices(), 3);
  for (int v = 0; v < sphere.num_vertices(); ++v)
    expected.row(v) << 10.0 - 2.0 * sphere.V()(v, 1), 2.0 * sphere.V()(v, 0), 2.0 * sphere.V()(v, 2);
  EXPECT_LE(max_difference(moved.V(), expected), 1e-6);

  // A parent node's matrix (column-major) composes with the child's transform.
  std::string bytes = glb(sphere.V(), sphere.F(), true, 4, R"(,"scale":[3,3,3])");
  const std::string from = R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"scale":[3,3,3]}])";
  const std::string to =
      R"("scenes":[{"nodes":[1]}],"nodes":[{"mesh":0,"scale":[3,3,3]},{"children":[0],"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,0,5,0,1]}])";
  // Both spellings have the same length modulo padding; rebuild the GLB around the edited JSON.
  const uint32_t json_length = static_cast<uint32_t>(static_cast<unsigned char>(bytes[12])) |
                               (static_cast<uint32_t>(static_cast<unsigned char>(bytes[13])) << 8);
  std::string json = bytes.substr(20, json_length);
  ASSERT_NE(json.find(from), std::string::npos);
  json.replace(json.find(from), from.size(), to);
  while (json.size() % 4) json += ' ';
  const std::string rest = bytes.substr(20 + json_length);
  std::string edited = "glTF";
  put_u32(&edited, 2);
  put_u32(&edited, static_cast<uint32_t>(20 + json.size() + rest.size()));
  put_u32(&edited, static_cast<uint32_t>(json.size()));
  edited += "JSON" + json + rest;
  write_bytes(dir.file("parent.glb"), edited);
  const Mesh child = read_mesh(dir.file("parent.glb"));
  for (int v = 0; v < sphere.num_vertices(); ++v)
    expected.row(v) << 3.0 * sphere.V()(v, 0), 3.0 * sphere.V()(v, 1) + 5.0, 3.0 * sphere.V()(v, 2);
  EXPECT_LE(max_difference(child.V(), expected), 1e-6);
}

TEST(ReadMesh, GlbTriangleSoupIsWelded) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_bytes(dir.file("soup.glb"), glb(sphere.V(), sphere.F(), false));
  const Mesh back = read_mesh(dir.file("soup.glb"));
  EXPECT_EQ(back.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(back.num_faces(), sphere.num_faces());
  EXPECT_EQ(back.report().boundary_loops, 0);
}

TEST(ReadMesh, GlbTriangleStripAndFanKeepOrientation) {
  TempDir dir("hskel-io");
  // A unit square as 4 vertices: strip order zig-zags, fan order goes around. Both must give two triangles
  // counter-clockwise seen from +z.
  Eigen::MatrixX3d strip_V(4, 3), fan_V(4, 3);
  strip_V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  fan_V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  // glb() writes an unindexed soup of 3 corners per row of F; rows (0 1 2) (3 3 3) put the 4 vertices
  // first, and the accessor count is then cut to 4.
  Eigen::MatrixX3i rows(2, 3);
  rows << 0, 1, 2, 3, 3, 3;
  for (int mode : {5, 6}) {
    std::string bytes = glb(mode == 5 ? strip_V : fan_V, rows, false, mode);
    const std::string from = R"("count":6,)";
    ASSERT_NE(bytes.find(from), std::string::npos);
    bytes.replace(bytes.find(from), from.size(), R"("count":4,)");
    const std::string path = dir.file("strip" + std::to_string(mode) + ".glb");
    write_bytes(path, bytes);
    const Mesh m = read_mesh(path);
    ASSERT_EQ(m.num_faces(), 2) << "mode " << mode;
    EXPECT_NEAR(m.area(), 1.0, 1e-12);
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector3d a = m.V().row(m.F()(f, 0)), b = m.V().row(m.F()(f, 1)),
                            c = m.V().row(m.F()(f, 2));
      EXPECT_GT((b - a).cross(c - a).z(), 0.0) << "mode " << mode << " face " << f;
    }
  }
}

TEST(ReadMesh, GltfWithExternalBuffer) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(1);
  const std::string bytes = glb(sphere.V(), sphere.F());
  const uint32_t json_length = static_cast<uint32_t>(static_cast<unsigned char>(bytes[12])) |
                               (static_cast<uint32_t>(static_cast<unsigned char>(bytes[13])) << 8);
  std::string json = bytes.substr(20, json_length);
  const std::string bin = bytes.substr(20 + json_length + 8);
  const std::string from = R"("buffers":[{"byteLength":)";
  json.replace(json.find(from), from.size(), R"("buffers":[{"uri":"sphere.bin","byteLength":)");
  write_bytes(dir.file("sphere.gltf"), json);
  write_bytes(dir.file("sphere.bin"), bin);
  const Mesh back = read_mesh(dir.file("sphere.gltf"));
  EXPECT_EQ(back.F(), sphere.F());
  EXPECT_LE(max_difference(back.V(), sphere.V()), 1e-7);

  std::filesystem::remove(dir.file("sphere.bin"));
  expect_io_error(dir.file("sphere.gltf"), "sphere.bin");
}

TEST(ReadMesh, GltfGoesThroughTinygltf) {
  // Debian's libdraco (pulled in by Assimp) exports an older, incompatible tinygltf. When it precedes
  // libtinygltf in the link order, read_mesh() detects it and falls back to Assimp, which drops faces with
  // bad indices silently. The fix is in CMake: link TinyGLTF::TinyGLTF before assimp::assimp.
  EXPECT_FALSE(gltf_falls_back_to_assimp())
      << "tinygltf is shadowed by libdraco's copy: glTF is read through Assimp (fix the link order)";
}

// ---------------------------------------------------------------------------------------------------------
// Assimp formats.

TEST(ReadMesh, DaeIsWeldedAndTransformed) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_bytes(dir.file("sphere.dae"), dae(sphere, 4.0));
  const Mesh back = read_mesh(dir.file("sphere.dae"));
  EXPECT_EQ(back.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(back.num_faces(), sphere.num_faces());
  Eigen::MatrixX3d expected = sphere.V();
  expected.col(0).array() += 4.0;
  EXPECT_LE(max_distance_to_vertices(back.V(), expected), 1e-6);
}

TEST(ReadMesh, FbxIsWeldedAndTransformed) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_bytes(dir.file("sphere.fbx"), fbx(sphere, 4.0));
  const Mesh back = read_mesh(dir.file("sphere.fbx"));
  EXPECT_EQ(back.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(back.num_faces(), sphere.num_faces());
  Eigen::MatrixX3d expected = sphere.V();
  expected.col(0).array() += 4.0;
  EXPECT_LE(max_distance_to_vertices(back.V(), expected), 1e-5);
}

// ---------------------------------------------------------------------------------------------------------
// Failure paths common to all formats.

TEST(ReadMeshErrors, MissingFileDirectoryAndUnsupportedExtension) {
  TempDir dir("hskel-io");
  expect_io_error(dir.file("nothing.obj"), "no such file");
  std::filesystem::create_directories(dir.file("folder.obj"));
  expect_io_error(dir.file("folder.obj"), "directory");
  write_bytes(dir.file("points.xyz"), "0 0 0\n");
  expect_io_error(dir.file("points.xyz"), "unsupported file extension '.xyz'");
  write_bytes(dir.file("noext"), "0 0 0\n");
  expect_io_error(dir.file("noext"), "unsupported file extension");
  // A pipe would block a reader forever.
  ASSERT_EQ(::mkfifo(dir.file("pipe.obj").c_str(), 0600), 0);
  expect_io_error(dir.file("pipe.obj"), "not a regular file");
}

TEST(ReadMeshErrors, EmptyFileOfEveryFormat) {
  TempDir dir("hskel-io");
  for (const char* ext : {".obj", ".ply", ".off", ".stl", ".gltf", ".glb", ".fbx", ".dae"}) {
    const std::string path = dir.file(std::string("empty") + ext);
    write_bytes(path, "");
    EXPECT_THROW(read_mesh(path), IoError) << ext;
    expect_io_error(path, "empty");
  }
}

TEST(ReadMeshErrors, GarbageBytesOfEveryFormat) {
  TempDir dir("hskel-io");
  for (const char* ext : {".obj", ".ply", ".off", ".stl", ".gltf", ".glb", ".fbx", ".dae"}) {
    for (size_t n : {size_t(7), size_t(100), size_t(5000)}) {
      const std::string path = dir.file("garbage" + std::to_string(n) + ext);
      write_bytes(path, garbage(n, static_cast<unsigned>(n)));
      EXPECT_THROW(read_mesh(path), IoError) << ext << " " << n;
    }
  }
  // Text that is not a mesh.
  for (const char* ext : {".obj", ".ply", ".off", ".stl", ".gltf", ".dae", ".fbx"}) {
    const std::string path = dir.file(std::string("readme") + ext);
    write_bytes(path, "This is not a mesh.\nJust some words, 1 2 3.\n");
    EXPECT_THROW(read_mesh(path), IoError) << ext;
  }
}

// Writes `bytes` cut at several lengths (all shorter than the file) and expects IoError for each.
void expect_truncations_fail(const TempDir& dir, const std::string& name, const std::string& bytes,
                             const std::vector<double>& fractions) {
  for (double fraction : fractions) {
    const std::string path = dir.file("cut" + std::to_string(static_cast<int>(fraction * 100)) + "_" + name);
    write_bytes(path, bytes.substr(0, static_cast<size_t>(fraction * static_cast<double>(bytes.size()))));
    EXPECT_THROW(read_mesh(path), IoError) << name << " cut at " << fraction;
  }
}

TEST(ReadMeshErrors, TruncatedObj) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_mesh(dir.file("sphere.obj"), sphere);
  const std::string bytes = read_bytes(dir.file("sphere.obj"));
  // Cuts inside the vertex block leave no faces or a partial `v` line.
  expect_truncations_fail(dir, "sphere.obj", bytes, {0.1, 0.3, 0.5, 0.6});
  // A face referring past the last vertex (e.g. the vertex block of a reordered file was cut).
  write_bytes(dir.file("missing_vertex.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  expect_io_error(dir.file("missing_vertex.obj"),
                  "line 5: face references vertex 4 but the file defines only 3");
  write_bytes(dir.file("partial_face.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2");
  expect_io_error(dir.file("partial_face.obj"), "fewer than 3 vertices");
  write_bytes(dir.file("relative.obj"), "v 0 0 0\nf -1 -2 -3\nv 1 0 0\n");
  expect_io_error(dir.file("relative.obj"), "relative vertex");
  write_bytes(dir.file("zero.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expect_io_error(dir.file("zero.obj"), "cannot parse face vertex");
}

TEST(ReadMeshErrors, TruncatedPly) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  write_mesh(dir.file("binary.ply"), sphere);
  const std::string binary = read_bytes(dir.file("binary.ply"));
  expect_truncations_fail(dir, "binary.ply", binary, {0.01, 0.1, 0.5, 0.9, 0.999});
  write_bytes(dir.file("half_binary.ply"), binary.substr(0, binary.size() / 2));
  expect_io_error(dir.file("half_binary.ply"), "truncated");

  WriteMeshOptions ascii;
  ascii.ply_binary = false;
  write_mesh(dir.file("ascii.ply"), sphere, {}, ascii);
  const std::string text = read_bytes(dir.file("ascii.ply"));
  expect_truncations_fail(dir, "ascii.ply", text, {0.01, 0.1, 0.5, 0.9, 0.995});

  // Counts that cannot be honest must fail before any allocation.
  std::string huge = binary;
  huge.replace(huge.find("element vertex 162"), 18, "element vertex 999999999999");
  write_bytes(dir.file("huge.ply"), huge);
  expect_io_error(dir.file("huge.ply"), "truncated");
  // A face index past the vertex count.
  std::string bad = text;
  const size_t index = bad.rfind("\n3 ") + 3;
  bad.replace(index, bad.find(' ', index) - index, "999");
  write_bytes(dir.file("bad_index.ply"), bad);
  expect_io_error(dir.file("bad_index.ply"), "references vertex 999");
}

TEST(ReadMeshErrors, TruncatedOffAndStl) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  const std::string off = off_text(sphere);
  expect_truncations_fail(dir, "sphere.off", off, {0.01, 0.1, 0.5, 0.9});
  write_bytes(dir.file("half.off"), off.substr(0, off.size() / 2));
  expect_io_error(dir.file("half.off"), "truncated");

  const std::string binary = stl_binary(sphere);
  expect_truncations_fail(dir, "binary.stl", binary, {0.1, 0.5, 0.9, 0.999});
  write_bytes(dir.file("half_binary.stl"), binary.substr(0, binary.size() / 2));
  expect_io_error(dir.file("half_binary.stl"), "binary STL header declares 320 triangles");

  const std::string ascii = stl_ascii(sphere);
  expect_truncations_fail(dir, "ascii.stl", ascii, {0.1, 0.5, 0.9, 0.999});
  write_bytes(dir.file("half_ascii.stl"), ascii.substr(0, ascii.rfind("endloop")));
  EXPECT_THROW(read_mesh(dir.file("half_ascii.stl")), IoError);
}

TEST(ReadMeshErrors, TruncatedGltfDaeFbx) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  const std::string g = glb(sphere.V(), sphere.F());
  expect_truncations_fail(dir, "sphere.glb", g, {0.01, 0.1, 0.5, 0.9, 0.999});
  expect_truncations_fail(dir, "sphere.dae", dae(sphere), {0.1, 0.5, 0.9});
  expect_truncations_fail(dir, "sphere.fbx", fbx(sphere), {0.1, 0.5, 0.9});

  // Assimp 5.2 loops forever on a non-digit in a COLLADA index list; read_mesh must fail instead.
  for (const char* bad : {"x", "5.0", "-1"}) {
    std::string d = dae(sphere);
    const size_t p = d.find("<p>") + 3;
    d.replace(p, d.find(' ', p) - p, bad);
    write_bytes(dir.file("bad_p.dae"), d);
    expect_io_error(dir.file("bad_p.dae"), "index list");
  }

  // A consistent GLB whose accessor claims more vertices than its buffer holds.
  std::string overrun = g;
  const std::string from = R"("count":162,)";
  ASSERT_NE(overrun.find(from), std::string::npos);
  overrun.replace(overrun.find(from), from.size(), R"("count":999,)");
  write_bytes(dir.file("overrun.glb"), overrun);
  EXPECT_THROW(read_mesh(dir.file("overrun.glb")), IoError);
  // An index past the vertex count.
  Eigen::MatrixX3i F = sphere.F();
  F(5, 1) = 500;
  write_bytes(dir.file("bad_index.glb"), glb(sphere.V(), F));
  if (!gltf_falls_back_to_assimp()) expect_io_error(dir.file("bad_index.glb"), "index 500 is out of range");
}

TEST(ReadMeshErrors, NonFiniteCoordinatesInEveryFormat) {
  TempDir dir("hskel-io");
  const Mesh sphere = test::icosphere(2);
  auto with_nan_line = [](std::string text, const std::string& prefix, int nth) {
    // Replaces the first number of the nth (0-based) line starting with `prefix`, not counting the first
    // line of the file, by "nan".
    size_t pos = 0;
    for (int i = 0; i <= nth; ++i) pos = text.find("\n" + prefix, pos + 1);
    const size_t b = pos + 1 + prefix.size();
    const size_t e = text.find(' ', b);
    return text.replace(b, e - b, "nan");
  };

  write_mesh(dir.file("s.obj"), sphere);
  write_bytes(dir.file("nan.obj"), with_nan_line(read_bytes(dir.file("s.obj")), "v ", 12));
  expect_io_error(dir.file("nan.obj"), "vertex 12 has a non-finite coordinate");
  write_bytes(dir.file("inf.obj"), "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_io_error(dir.file("inf.obj"), "vertex 1 has a non-finite coordinate");

  WriteMeshOptions ascii;
  ascii.ply_binary = false;
  write_mesh(dir.file("s.ply"), sphere, {}, ascii);
  std::string ply = read_bytes(dir.file("s.ply"));
  {
    size_t pos = ply.find("end_header\n") + 11;
    for (int i = 0; i < 12; ++i) pos = ply.find('\n', pos) + 1;
    ply.replace(pos, ply.find(' ', pos) - pos, "NaN");
  }
  write_bytes(dir.file("nan_ascii.ply"), ply);
  expect_io_error(dir.file("nan_ascii.ply"), "vertex 12 has a non-finite coordinate");

  write_mesh(dir.file("b.ply"), sphere);
  std::string bply = read_bytes(dir.file("b.ply"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&bply[bply.find("end_header\n") + 11 + 12 * 24 + 8], &nan, 8);  // y of vertex 12
  write_bytes(dir.file("nan_binary.ply"), bply);
  expect_io_error(dir.file("nan_binary.ply"), "vertex 12 has a non-finite coordinate");

  write_bytes(dir.file("nan.off"),
              with_nan_line(off_text(sphere), "", 14));  // 15th line after the first = vertex 12
  expect_io_error(dir.file("nan.off"), "vertex 12 has a non-finite coordinate");

  std::string stl = stl_binary(sphere);
  const float fnan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&stl[84 + 50 * 4 + 12 + 12], &fnan, 4);  // triangle 4, second corner = soup vertex 13
  write_bytes(dir.file("nan_binary.stl"), stl);
  expect_io_error(dir.file("nan_binary.stl"), "vertex 13 has a non-finite coordinate");
  write_bytes(dir.file("nan_ascii.stl"), with_nan_line(stl_ascii(sphere), "      vertex ", 0));
  expect_io_error(dir.file("nan_ascii.stl"), "vertex 0 has a non-finite coordinate");

  Eigen::MatrixX3d V = sphere.V();
  V(12, 2) = nan;
  write_bytes(dir.file("nan.glb"), glb(V, sphere.F()));
  expect_io_error(dir.file("nan.glb"), "vertex 12 has a non-finite coordinate");

  write_bytes(dir.file("nan.fbx"), fbx(sphere, 0.0, "nan"));
  expect_io_error(dir.file("nan.fbx"), "non-finite coordinate");
  std::string d = dae(sphere);
  const size_t array = d.find("\">", d.find("<float_array")) + 2;
  d.replace(array, d.find(' ', array) - array, "nan");
  write_bytes(dir.file("nan.dae"), d);
  expect_io_error(dir.file("nan.dae"), "non-finite coordinate");
}

TEST(ReadMeshErrors, FilesWithoutTriangles) {
  TempDir dir("hskel-io");
  write_bytes(dir.file("points.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
  expect_io_error(dir.file("points.obj"), "no triangles");
  write_bytes(dir.file("comments.obj"), "# nothing here\n\n");
  EXPECT_THROW(read_mesh(dir.file("comments.obj")), IoError);
  write_points_ply(dir.file("points.ply"), test::icosphere(1).V());
  expect_io_error(dir.file("points.ply"), "no triangles");
  write_bytes(dir.file("zero.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  expect_io_error(dir.file("zero.off"), "no triangles");
  std::string stl(80, ' ');
  put_u32(&stl, 0);
  write_bytes(dir.file("zero.stl"), stl);
  expect_io_error(dir.file("zero.stl"), "no triangles");
  const Mesh sphere = test::icosphere(1);
  write_bytes(dir.file("points.glb"), glb(sphere.V(), sphere.F(), true, 0));
  expect_io_error(dir.file("points.glb"), "no triangles");
  // All faces degenerate: a triangle repeated onto one point.
  write_bytes(dir.file("collapsed.obj"), "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n");
  expect_io_error(dir.file("collapsed.obj"), "no face left");
}

TEST(ReadMeshErrors, InvalidOptionsAreInvalidInput) {
  TempDir dir("hskel-io");
  write_mesh(dir.file("s.obj"), test::icosphere(1));
  ReadMeshOptions bad;
  bad.weld_tolerance = std::nan("");
  std::string why;
  EXPECT_FALSE(bad.is_valid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_THROW(read_mesh(dir.file("s.obj"), bad), InvalidInput);
  bad.weld_tolerance = 2.0;
  EXPECT_THROW(read_mesh(dir.file("s.obj"), bad), InvalidInput);
  EXPECT_TRUE(ReadMeshOptions{}.is_valid(&why));
}

// ---------------------------------------------------------------------------------------------------------
// clean_mesh.

TEST(ReadMeshClean, WeldToleranceExactAndDisabled) {
  // Two triangles sharing an edge, the shared corners duplicated with an offset of 1e-9 (diagonal ~1.4).
  Eigen::MatrixX3d V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1 + 1e-9, 0, 0, 1, 1, 0, 0, 1, 0;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  EXPECT_EQ(clean_mesh(V, F).num_vertices(), 4);  // default 1e-7 x diagonal welds both pairs
  ReadMeshOptions exact;
  exact.weld_tolerance = 0.0;
  const Mesh e = clean_mesh(V, F, exact);
  EXPECT_EQ(e.num_vertices(), 5);  // only the exact copy of (0, 1, 0)
  EXPECT_EQ(e.report().components, 1);
  ReadMeshOptions none;
  none.weld_tolerance = -1.0;
  const Mesh n = clean_mesh(V, F, none);
  EXPECT_EQ(n.num_vertices(), 6);
  EXPECT_EQ(n.report().components, 2);
}

TEST(ReadMeshClean, ExactWeldFoldsSignedZero) {
  Eigen::MatrixX3d V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, -0.0, 0, -0.0, 0, -1, 0, 1, 0, 0;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  ReadMeshOptions exact;
  exact.weld_tolerance = 0.0;
  EXPECT_EQ(clean_mesh(V, F, exact).num_vertices(), 4);
}

TEST(ReadMeshClean, DropsDegenerateDuplicateFacesAndUnreferencedVerticesKeepingOrder) {
  Eigen::MatrixX3d V(7, 3);
  V << 0, 0, 0,  //
      5, 5, 5,   // 1: unreferenced
      1, 0, 0,   //
      0, 1, 0,   //
      2, 0, 0,   // 4: collinear with 0 and 2
      1, 1, 0,   //
      1, 0, 0;   // 6: copy of 2
  Eigen::MatrixX3i F(6, 3);
  F << 0, 2, 3,  //
      2, 5, 3,   //
      3, 0, 2,   // duplicate of face 0 (rotated)
      0, 2, 4,   // zero area
      0, 6, 2,   // repeated vertex after welding
      3, 2, 5;   // duplicate of face 1 with the opposite orientation
  CapturedLog log;
  const Mesh m = clean_mesh(V, F, {}, log.reporter, "test");
  EXPECT_EQ(m.num_vertices(), 4);
  EXPECT_EQ(m.num_faces(), 2);
  Eigen::MatrixX3d expected_V(4, 3);
  expected_V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  EXPECT_EQ(m.V(), expected_V);
  Eigen::MatrixX3i expected_F(2, 3);
  expected_F << 0, 1, 2, 1, 3, 2;
  EXPECT_EQ(m.F(), expected_F);
  EXPECT_TRUE(log.contains("test: welded 1 vertex(es)"));
  EXPECT_TRUE(log.contains("test: dropped 1 face(s) with a repeated vertex"));
  EXPECT_TRUE(log.contains("test: dropped 1 zero-area face(s)"));
  EXPECT_TRUE(log.contains("test: dropped 2 duplicate face(s)"));
  EXPECT_TRUE(log.contains("test: dropped 2 unreferenced vertex(es)"));  // 1, and 4 once its face is gone

  ReadMeshOptions keep;
  keep.remove_unreferenced_vertices = false;
  keep.remove_degenerate_faces = false;
  const Mesh k = clean_mesh(V, F, keep);
  EXPECT_EQ(k.num_vertices(), 6);  // only the welded copy goes
  EXPECT_EQ(k.num_faces(), 3);     // the zero-area face stays
  EXPECT_EQ(k.report().unreferenced_vertices, 1);
}

TEST(ReadMeshClean, CleanMeshIsIdentityOnCleanMeshes) {
  const Mesh sphere = test::icosphere(3);
  CapturedLog log;
  const Mesh same = clean_mesh(sphere.V(), sphere.F(), {}, log.reporter);
  EXPECT_EQ(same.V(), sphere.V());
  EXPECT_EQ(same.F(), sphere.F());
  EXPECT_TRUE(log.warnings.empty());
}

TEST(ReadMeshClean, RejectsBadArrays) {
  Eigen::MatrixX3d V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Eigen::MatrixX3i F(1, 3);
  F << 0, 1, 3;
  EXPECT_THROW(clean_mesh(V, F), InvalidInput);
  F << 0, 1, 2;
  V(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(clean_mesh(V, F), InvalidInput);
  EXPECT_THROW(clean_mesh(Eigen::MatrixX3d(0, 3), Eigen::MatrixX3i(0, 3)), InvalidInput);
}

// ---------------------------------------------------------------------------------------------------------
// Shared data.

TEST(ReadMeshShared, FoxGlbSoupIsWelded) {
  HSKEL_REQUIRE_SHARED(path, "gltf-rigged/Fox.glb");
  CapturedLog log;
  const Mesh fox = read_mesh(path, {}, log.reporter);
  std::cout << "Fox.glb: " << fox.num_vertices() << " vertices after welding 1728 corners, "
            << fox.report().boundary_loops << " boundary loops, " << fox.num_components()
            << " component(s)\n";
  RecordProperty("fox_vertices", fox.num_vertices());
  EXPECT_EQ(fox.num_faces(), 576);
  EXPECT_LT(fox.num_vertices(), 1728 / 4);
  EXPECT_LE(fox.report().boundary_loops, 2);
  EXPECT_EQ(fox.num_components(), 1);
  EXPECT_TRUE(log.contains("Fox.glb: welded"));
  // Skinned mesh: bind-pose positions as stored (the accessor's min/max).
  const Eigen::RowVector3d lo = fox.V().colwise().minCoeff(), hi = fox.V().colwise().maxCoeff();
  EXPECT_NEAR(lo[0], -12.592718124389648, 1e-6);
  EXPECT_NEAR(hi[1], 78.90718841552734, 1e-6);
  EXPECT_NEAR(lo[2], -88.09500122070312, 1e-6);
}

TEST(ReadMeshShared, HorsePosesHasHoles) {
  HSKEL_REQUIRE_SHARED(path, "sumner-deftransfer/horse-poses/horse-poses.obj");
  CapturedLog log;
  const Mesh horse = read_mesh(path, {}, log.reporter);
  EXPECT_EQ(horse.num_vertices(), 8431);
  EXPECT_EQ(horse.num_faces(), 16843);
  EXPECT_GT(horse.report().boundary_loops, 0);
  EXPECT_TRUE(
      log.contains("horse-poses.obj: " + std::to_string(horse.report().boundary_loops) + " boundary loop"));
}

TEST(ReadMeshShared, CatReferenceNormalsDoNotSplitVertices) {
  HSKEL_REQUIRE_SHARED(path, "sumner-deftransfer/cat-poses/cat-reference.obj");
  const Mesh cat = read_mesh(path);
  EXPECT_EQ(cat.num_vertices(), 7207);
  EXPECT_EQ(cat.num_faces(), 14410);
}

TEST(ReadMeshShared, WolfHasThreeComponents) {
  HSKEL_REQUIRE_SHARED(path, "hyperspectral-skinning-gt/wolf-all/wolf_clean.obj");
  CapturedLog log;
  const Mesh wolf = read_mesh(path, {}, log.reporter);
  EXPECT_EQ(wolf.num_vertices(), 5075);
  EXPECT_EQ(wolf.num_faces(), 10018);
  EXPECT_EQ(wolf.num_components(), 3);
  EXPECT_TRUE(log.contains("wolf_clean.obj: 3 connected components"));
}

TEST(ReadMeshShared, PosesKeepOneTriangulation) {
  HSKEL_REQUIRE_SHARED(rest, "sumner-deftransfer/horse-poses/horse-poses.obj");
  HSKEL_REQUIRE_SHARED(pose, "sumner-deftransfer/horse-poses/5.obj");
  // The clean-up must not renumber poses differently: the same faces come back for every pose.
  EXPECT_EQ(read_mesh(rest).F(), read_mesh(pose).F());
}

}  // namespace
}  // namespace hskel
