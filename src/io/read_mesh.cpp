#include "hskel/io/read_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <new>
#include <system_error>

#include "hskel/core/error.h"
#include "mesh_readers.h"

namespace hskel {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

io_detail::RawMesh read_raw(const std::string& path, const std::string& ext) {
  using namespace io_detail;
  if (ext == ".gltf" || ext == ".glb") {
    std::string shadow;
    if (tinygltf_is_usable(&shadow)) return read_gltf(path, ext == ".glb");
    RawMesh raw = read_assimp(path);
    raw.notes.push_back("read through Assimp because tinygltf is shadowed by the incompatible copy in " +
                        shadow + " (link TinyGLTF before Assimp/draco to use tinygltf)");
    return raw;
  }
  if (ext == ".fbx" || ext == ".dae") return read_assimp(path);
  const std::string bytes = read_file_bytes(path);
  if (bytes.empty()) fail("the file is empty");
  if (ext == ".obj") return read_obj(bytes);
  if (ext == ".ply") return read_ply(bytes);
  if (ext == ".off") return read_off(bytes);
  return read_stl(bytes);
}

}  // namespace

Mesh read_mesh(const std::string& path, const ReadMeshOptions& options, const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("read_mesh: invalid ReadMeshOptions: " + why);
  const std::string name = std::filesystem::path(path).filename().string();
  auto io_error = [&](const std::string& problem) { return IoError(path + ": " + problem); };

  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw io_error("no such file");
  if (std::filesystem::is_directory(status)) throw io_error("is a directory, not a mesh file");
  // Devices and pipes could be read forever.
  if (!std::filesystem::is_regular_file(status)) throw io_error("not a regular file");
  const std::string ext = lower_extension(path);
  static const char* const supported[] = {".obj", ".ply", ".off", ".stl", ".gltf", ".glb", ".fbx", ".dae"};
  if (std::find(std::begin(supported), std::end(supported), ext) == std::end(supported))
    throw io_error("unsupported file extension '" + ext +
                   "' (supported: .obj .ply .off .stl .gltf .glb .fbx .dae)");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size == 0) throw io_error("the file is empty");

  io_detail::RawMesh raw;
  try {
    raw = read_raw(path, ext);
  } catch (const IoError& e) {
    throw io_error(e.what());
  } catch (const std::bad_alloc&) {
    throw io_error("out of memory while reading (corrupt element counts?)");
  } catch (const std::exception& e) {
    throw io_error("reader failed: " + io_detail::printable(e.what()));
  } catch (...) {
    throw io_error("reader failed with an unknown exception");
  }

  if (raw.triangles.empty()) throw io_error("contains no triangles");
  const int nv = raw.num_vertices();
  for (int i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(raw.positions[3 * static_cast<size_t>(i) + k]))
        throw io_error("vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or Inf)");
  for (const std::string& note : raw.notes) reporter.warn(name + ": " + note);

  Eigen::MatrixX3d V(nv, 3);
  for (int i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k) V(i, k) = raw.positions[3 * static_cast<size_t>(i) + k];
  const int nf = raw.num_triangles();
  Eigen::MatrixX3i F(nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) F(f, k) = raw.triangles[3 * static_cast<size_t>(f) + k];
  raw = {};

  Mesh mesh;
  try {
    mesh = clean_mesh(std::move(V), std::move(F), options, reporter, name);
  } catch (const InvalidInput& e) {
    // clean_mesh prefixes its messages with `name`; the error names the full path instead.
    std::string message = e.what();
    if (message.rfind(name + ": ", 0) == 0) message.erase(0, name.size() + 2);
    throw io_error(message);
  }
  for (const std::string& line : mesh.report().describe()) reporter.warn(name + ": " + line);
  reporter.info(name + ": " + std::to_string(mesh.num_vertices()) + " vertices, " +
                std::to_string(mesh.num_faces()) + " triangles");
  return mesh;
}

}  // namespace hskel
