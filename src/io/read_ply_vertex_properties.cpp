#include "hskel/io/read_ply_vertex_properties.h"

#include <filesystem>
#include <new>
#include <system_error>

#include "hskel/core/error.h"
#include "mesh_readers.h"
#include "ply_parser.h"

namespace hskel {

std::map<std::string, Eigen::VectorXd> read_ply_vertex_properties(const std::string& path) {
  io_detail::PlyContent ply;
  try {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) io_detail::fail("no such file");
    if (!std::filesystem::is_regular_file(status)) io_detail::fail("not a regular file");
    const std::string bytes = io_detail::read_file_bytes(path);
    if (bytes.empty()) io_detail::fail("the file is empty");
    ply = io_detail::parse_ply(bytes, true, false);
  } catch (const IoError& e) {
    throw IoError(path + ": " + e.what());
  } catch (const std::bad_alloc&) {
    throw IoError(path + ": out of memory while reading (corrupt element counts?)");
  } catch (const std::exception& e) {
    throw IoError(path + ": " + e.what());
  }
  std::map<std::string, Eigen::VectorXd> out;
  for (size_t p = 0; p < ply.vertex_property_names.size(); ++p)
    out[ply.vertex_property_names[p]] = Eigen::Map<const Eigen::VectorXd>(
        ply.vertex_columns[p].data(), static_cast<Eigen::Index>(ply.vertex_columns[p].size()));
  return out;
}

}  // namespace hskel
