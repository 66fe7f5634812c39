// Helpers shared by the benchmarks: loading shared data once per process.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "hskel/io/read_mesh.h"
#include "hskel/mesh/mesh.h"

namespace hskel::bench {

inline std::string shared_data(const std::string& relative) {
  const auto p = std::filesystem::path(HSKEL_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

// Loads (and caches) a shared mesh; nullptr when ../shared/data is missing.
inline const Mesh* shared_mesh(const std::string& relative) {
  static std::map<std::string, std::unique_ptr<Mesh>> cache;
  auto it = cache.find(relative);
  if (it != cache.end()) return it->second.get();
  const std::string path = shared_data(relative);
  std::unique_ptr<Mesh> m;
  if (!path.empty()) m = std::make_unique<Mesh>(read_mesh(path));
  return (cache[relative] = std::move(m)).get();
}

}  // namespace hskel::bench
