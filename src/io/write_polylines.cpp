#include "hskel/io/write_polylines.h"

#include <cstdio>
#include <memory>

#include "hskel/core/error.h"

namespace hskel {
namespace {

struct File {
  std::FILE* f;
  std::string path;
  explicit File(const std::string& p) : f(std::fopen(p.c_str(), "w")), path(p) {
    if (!f) throw IoError(path + ": cannot open for writing");
  }
  ~File() {
    if (f) std::fclose(f);
  }
  void close() {
    const bool bad = std::ferror(f) != 0;
    const int rc = std::fclose(f);
    f = nullptr;
    if (bad || rc != 0) throw IoError(path + ": write failed (disk full?)");
  }
};

}  // namespace

void write_polylines_obj(const std::string& path, const std::vector<Polyline>& polylines) {
  File out(path);
  std::fprintf(out.f, "# hskel polylines: %zu\n", polylines.size());
  long base = 1;
  for (const auto& pl : polylines) {
    for (int i = 0; i < pl.points.rows(); ++i)
      std::fprintf(out.f, "v %.9g %.9g %.9g\n", pl.points(i, 0), pl.points(i, 1), pl.points(i, 2));
    if (pl.points.rows() >= 2) {
      std::fprintf(out.f, "l");
      for (int i = 0; i < pl.points.rows(); ++i) std::fprintf(out.f, " %ld", base + i);
      if (pl.closed) std::fprintf(out.f, " %ld", base);
      std::fprintf(out.f, "\n");
    }
    base += pl.points.rows();
  }
  out.close();
}

void write_graph_obj(const std::string& path, const Eigen::MatrixX3d& nodes,
                     const std::vector<std::pair<int, int>>& edges) {
  File out(path);
  std::fprintf(out.f, "# hskel graph: %ld nodes, %zu edges\n", static_cast<long>(nodes.rows()), edges.size());
  for (int i = 0; i < nodes.rows(); ++i)
    std::fprintf(out.f, "v %.9g %.9g %.9g\n", nodes(i, 0), nodes(i, 1), nodes(i, 2));
  for (const auto& [a, b] : edges) {
    if (a < 0 || b < 0 || a >= nodes.rows() || b >= nodes.rows())
      throw InvalidInput("write_graph_obj: edge (" + std::to_string(a) + ", " + std::to_string(b) +
                         ") out of range");
    std::fprintf(out.f, "l %d %d\n", a + 1, b + 1);
  }
  out.close();
}

}  // namespace hskel
