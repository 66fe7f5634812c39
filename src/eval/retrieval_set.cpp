#include "hskel/eval/retrieval_set.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>

#include "hskel/core/error.h"
#include "hskel/eval/shared_datasets.h"
#include "hskel/io/read_mesh.h"

namespace fs = std::filesystem;

namespace hskel {
namespace {

std::string numbered(const std::string& prefix, int k) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "-%02d", k);
  return prefix + buf;
}

void add_set(std::vector<LabelledShape>& out, const BenchmarkDataset& d, const std::string& label,
             size_t count) {
  int k = 0;
  for (const auto& shape : out) k += shape.label == label;
  for (size_t i = 0; i < std::min(count, d.poses.size()); ++i) {
    LabelledShape s;
    s.label = label;
    s.name = numbered(label, k++);
    s.file = d.files[i];
    s.mesh = d.poses[i];
    out.push_back(std::move(s));
  }
}

void add_primitive(std::vector<LabelledShape>& out, const fs::path& data, const std::string& name,
                   const std::vector<std::string>& relative, const Reporter& reporter) {
  const fs::path root = data / "hyperspectral-skinning-gt" / (name + "-all");
  int k = 0;
  for (const auto& r : relative) {
    LabelledShape s;
    s.label = name;
    s.name = numbered(name, k++);
    s.file = (root / r).string();
    s.mesh = read_mesh(s.file, {}, reporter);
    out.push_back(std::move(s));
  }
}

double unit_jitter(std::mt19937& rng) { return 2.0 * (static_cast<double>(rng()) / 4294967295.0) - 1.0; }

}  // namespace

bool RetrievalSetOptions::is_valid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (faces < 100) return fail("faces must be >= 100");
  if (!(edge_jitter >= 0.0 && edge_jitter < 1.0)) return fail("edge_jitter must be in [0, 1)");
  return true;
}

std::vector<LabelledShape> load_retrieval_set(const std::string& data_dir, const RetrievalSetOptions& options,
                                              const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("retrieval set options: " + why);
  std::vector<LabelledShape> out;
  // horse-16 = the 11 horse poses, then the first 5 gallop frames, which horse-gallop holds too.
  add_set(out, load_shared_datasets(data_dir, {"horse-16"}, reporter)[0], "horse", 11);
  add_set(out, load_shared_datasets(data_dir, {"horse-gallop"}, reporter)[0],
          options.gallop_is_horse ? "horse" : "horse-gallop", 12);
  const std::pair<const char*, const char*> sets[] = {{"cat", "cat"},
                                                      {"lion", "lion"},
                                                      {"crane", "crane"},
                                                      {"samba", "samba"},
                                                      {"wolf", "wolf"},
                                                      {"cow", "cow"},
                                                      {"cheburashka", "cheburashka"},
                                                      {"fox-run", "fox"}};
  for (const auto& [set, label] : sets) {
    const BenchmarkDataset d = load_shared_datasets(data_dir, {set}, reporter)[0];
    add_set(out, d, label, d.poses.size());
  }
  if (options.primitives) {
    const fs::path data(data_dir);
    add_primitive(out, data, "cylinder",
                  {"cylinder.obj", "poses-1/cylinder-1.obj", "poses-1/cylinder-2.obj",
                   "poses-1/cylinder-3.obj", "poses-1/cylinder-4.obj", "poses-2/cylinder-1.obj",
                   "poses-2/cylinder-2.obj", "poses-2/cylinder-3.obj", "poses-2/cylinder-4.obj"},
                  reporter);
    add_primitive(out, data, "cube",
                  {"cube.obj", "poses-1/cube-1.obj", "poses-1/cube-2.obj", "poses-1/cube-3.obj",
                   "poses-1/cube-4.obj", "poses-2/cube-1.obj"},
                  reporter);
  }
  return out;
}

std::vector<LabelledShape> remesh_retrieval_set(const std::vector<LabelledShape>& shapes,
                                                const std::function<Mesh(const Mesh&, double, bool)>& remesh,
                                                const RetrievalSetOptions& options,
                                                const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("retrieval set options: " + why);
  if (!remesh) throw InvalidInput("remesh_retrieval_set: no remeshing function");
  std::mt19937 rng(options.seed);
  std::vector<LabelledShape> out;
  for (size_t i = 0; i < shapes.size(); ++i) {
    reporter.progress("remesh", static_cast<double>(i) / static_cast<double>(shapes.size()));
    const LabelledShape& s = shapes[i];
    const double base = 1.08 * std::sqrt(4.0 * s.mesh.area() / (std::sqrt(3.0) * options.faces));
    const double edge = base * (1.0 + options.edge_jitter * unit_jitter(rng));
    LabelledShape r = s;
    try {
      r.mesh = remesh(s.mesh, edge, options.watertight);
    } catch (const Error& e) {
      throw InvalidInput("remeshing " + s.name + " (" + s.file + ") failed: " + e.what());
    }
    out.push_back(std::move(r));
  }
  reporter.progress("remesh", 1.0);
  return out;
}

std::string retrieval_labels(const std::vector<LabelledShape>& shapes) {
  std::string out;
  for (const auto& s : shapes) out += s.name + ".obj " + s.label + "\n";
  return out;
}

}  // namespace hskel
