#include "hskel/io/write_mesh.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {
namespace {

using Fields = std::map<std::string, Eigen::VectorXd>;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void check_fields(const Fields& fields, Eigen::Index n, const char* what) {
  for (const auto& [name, values] : fields) {
    bool ok = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
    for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!ok)
      throw InvalidInput("field name '" + name +
                         "' is not a valid PLY identifier (letters, digits, '_'; not starting with a digit)");
    if (name == "x" || name == "y" || name == "z")
      throw InvalidInput("field name '" + name + "' collides with a coordinate");
    if (values.size() != n)
      throw InvalidInput("field '" + name + "' has " + std::to_string(values.size()) +
                         " values but there are " + std::to_string(n) + " " + what);
  }
}

// Output buffered in memory and written in one go, so that a failure is reported once with errno.
class Output {
 public:
  void text(const char* s) { buf_.append(s); }
  void number(double x) {
    char b[32];
    // %.17g round-trips every double exactly.
    const int n = std::snprintf(b, sizeof b, "%.17g", x);
    buf_.append(b, static_cast<size_t>(n));
  }
  void integer(long long i) { buf_.append(std::to_string(i)); }
  void f64_le(double x) {
    uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    for (int k = 0; k < 8; ++k) buf_.push_back(static_cast<char>((u >> (8 * k)) & 0xff));
  }
  void i32_le(int32_t x) {
    const auto u = static_cast<uint32_t>(x);
    for (int k = 0; k < 4; ++k) buf_.push_back(static_cast<char>((u >> (8 * k)) & 0xff));
  }
  void u8(unsigned char c) { buf_.push_back(static_cast<char>(c)); }

  void save(const std::string& path) const {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw IoError(path + ": cannot open for writing: " + std::strerror(errno));
    const size_t written = std::fwrite(buf_.data(), 1, buf_.size(), f);
    const int write_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (written != buf_.size() || !closed)
      throw IoError(path + ": write failed: " + std::strerror(written != buf_.size() ? write_errno : errno));
  }

 private:
  std::string buf_;
};

void write_ply(const std::string& path, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i* F,
               const Fields& fields, bool binary, const VertexColors& colors) {
  Output out;
  out.text("ply\nformat ");
  out.text(binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n");
  out.text("comment written by hskel\nelement vertex ");
  out.integer(V.rows());
  out.text("\nproperty double x\nproperty double y\nproperty double z\n");
  for (const auto& field : fields) {
    out.text("property double ");
    out.text(field.first.c_str());
    out.text("\n");
  }
  if (colors.rows() > 0) out.text("property uchar red\nproperty uchar green\nproperty uchar blue\n");
  if (F) {
    out.text("element face ");
    out.integer(F->rows());
    out.text("\nproperty list uchar int vertex_indices\n");
  }
  out.text("end_header\n");
  std::vector<const Eigen::VectorXd*> columns;
  for (const auto& field : fields) columns.push_back(&field.second);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    for (int k = 0; k < 3; ++k) {
      if (binary) {
        out.f64_le(V(v, k));
      } else {
        if (k > 0) out.text(" ");
        out.number(V(v, k));
      }
    }
    for (const Eigen::VectorXd* c : columns) {
      if (binary) {
        out.f64_le((*c)[v]);
      } else {
        out.text(" ");
        out.number((*c)[v]);
      }
    }
    for (Eigen::Index k = 0; k < colors.cols() && colors.rows() > 0; ++k) {
      if (binary) {
        out.u8(colors(v, k));
      } else {
        out.text(" ");
        out.integer(colors(v, k));
      }
    }
    if (!binary) out.text("\n");
  }
  if (F) {
    for (Eigen::Index f = 0; f < F->rows(); ++f) {
      if (binary) {
        out.u8(3);
        for (int k = 0; k < 3; ++k) out.i32_le((*F)(f, k));
      } else {
        out.text("3");
        for (int k = 0; k < 3; ++k) {
          out.text(" ");
          out.integer((*F)(f, k));
        }
        out.text("\n");
      }
    }
  }
  out.save(path);
}

void write_obj(const std::string& path, const Mesh& mesh) {
  Output out;
  out.text("# written by hskel\n");
  const auto& V = mesh.V();
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    out.text("v");
    for (int k = 0; k < 3; ++k) {
      out.text(" ");
      out.number(V(v, k));
    }
    out.text("\n");
  }
  const auto& F = mesh.F();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    out.text("f");
    for (int k = 0; k < 3; ++k) {
      out.text(" ");
      out.integer(F(f, k) + 1LL);
    }
    out.text("\n");
  }
  out.save(path);
}

}  // namespace

void write_mesh(const std::string& path, const Mesh& mesh, const Fields& vertex_fields,
                const WriteMeshOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext != ".obj" && ext != ".ply")
    throw IoError(path + ": unsupported extension '" + ext + "' for writing (supported: .obj .ply)");
  check_fields(vertex_fields, mesh.num_vertices(), "vertices");
  if (options.vertex_colors.rows() != 0 && options.vertex_colors.rows() != mesh.num_vertices())
    throw InvalidInput("vertex_colors has " + std::to_string(options.vertex_colors.rows()) + " rows but there are " +
                       std::to_string(mesh.num_vertices()) + " vertices");
  if (ext == ".obj") {
    write_obj(path, mesh);
  } else {
    write_ply(path, mesh.V(), &mesh.F(), vertex_fields, options.ply_binary, options.vertex_colors);
  }
}

void write_points_ply(const std::string& path, const Eigen::MatrixX3d& points, const Fields& point_fields,
                      const WriteMeshOptions& options) {
  if (lower_extension(path) != ".ply")
    throw IoError(path + ": write_points_ply writes PLY files; the extension must be .ply");
  check_fields(point_fields, points.rows(), "points");
  if (options.vertex_colors.rows() != 0 && options.vertex_colors.rows() != points.rows())
    throw InvalidInput("vertex_colors needs one row per point");
  write_ply(path, points, nullptr, point_fields, options.ply_binary, options.vertex_colors);
}

}  // namespace hskel
