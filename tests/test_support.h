// Shared test fixtures: analytic meshes generated in code and access to ../shared/data.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hskel/eval/shared_datasets.h"
#include "hskel/mesh/mesh.h"
#include "hskel/skeleton/extract_options.h"
#include "hskel/synth/synthetic_figure.h"

namespace hskel::test {

// Icosphere of the given radius centred at the origin; `subdivisions` 1-to-4 splits (0 = icosahedron).
Mesh icosphere(int subdivisions, double radius = 1.0);
// Open cylinder (no caps) of radius r along z in [0, height], `segments` around, `rings` along.
Mesh open_cylinder(double radius, double height, int segments, int rings);
// Torus around z with major radius R and minor radius r.
Mesh torus(double R, double r, int major_segments, int minor_segments);

// The synthetic figure with these options changed from the defaults, generated once per test process and
// argument set (tests of several modules share the same small figures).
const SyntheticFigure& cached_synthetic_figure(int num_poses, double cell_size, unsigned seed = 1);

#ifdef HSKEL_HAVE_CGAL
// Poses `picked` of d remeshed as the benchmark remeshes them (run_benchmark.cpp), with their edge-length factors
// (the benchmark's seed gives one per pose): a target edge of factor x 1.08 x the equilateral edge for the pose's
// area and the set's face count (remesh_faces, or the first pose's).
std::vector<Mesh> remesh_like_the_benchmark(const BenchmarkDataset& d, const std::vector<size_t>& picked,
                                            const std::vector<double>& factor);
#endif

// A branch's centre path for the chain tests: `positions` points 0.01 apart, starting along x; at each (position,
// degrees) of `turns` the path turns in the xy plane (the point at that position is the bend's vertex).
std::vector<Eigen::Vector3d> turned_path(const std::vector<std::pair<int, double>>& turns, int positions = 41);
// One turn of `degrees` at position `bend`.
std::vector<Eigen::Vector3d> bent_path(int bend, double degrees, int positions = 41);

// EXPECT_EQ on every field of two ExtractOptions (exactly: they are compared after a round trip through a file).
void expect_same_options(const ExtractOptions& a, const ExtractOptions& b);

// Absolute path of a file under ../shared/data, or "" when it does not exist (a newcomer's clone).
std::string shared_data(const std::string& relative);

// A fresh empty temporary directory, removed by the caller's responsibility (tests write only there).
std::string temp_directory(const std::string& prefix);

// A temporary directory removed at the end of the test.
struct TempDir {
  std::string path;
  explicit TempDir(const std::string& prefix) : path(temp_directory(prefix)) {}
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (std::filesystem::path(path) / name).string(); }
};

}  // namespace hskel::test

// Skips the current test with a message when the shared data file is missing.
#define HSKEL_REQUIRE_SHARED(var, rel)                                                  \
  const std::string var = ::hskel::test::shared_data(rel);                              \
  if (var.empty()) GTEST_SKIP() << "../shared/data/" << (rel) << " not present: skipped"
