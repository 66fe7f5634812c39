#include "atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hskel/core/error.h"

namespace hskel::io_detail {

void write_file_atomically(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.filename().empty()) throw IoError(path + ": not a file name");
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw IoError(path + ": cannot write: the directory " + dir.string() + " does not exist");
  if (fs::is_directory(target, ec)) throw IoError(path + ": cannot write: it is a directory");
  // The process id keeps concurrent writers of the same target apart.
  const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw IoError(path + ": cannot write");
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw IoError(path + ": cannot write (" + ec.message() + ")");
  }
}

}  // namespace hskel::io_detail
