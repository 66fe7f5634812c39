// Internal to src/io: files written whole or not at all. The bytes go to a temporary file beside the target
// (same directory, so the rename stays on one file system), which is then renamed over it: a reader never
// sees a half written export, and a failed write leaves any previous file in place.
#pragma once

#include <string>

namespace hskel::io_detail {

// Throws IoError naming `path` when the temporary file cannot be written or renamed (it is removed then).
void write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace hskel::io_detail
