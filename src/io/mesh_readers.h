// Internal to src/io: the per-format readers behind read_mesh() and the helpers they share. Each reader
// returns the raw triangles of a file (positions in double, faces as vertex index triples, polygons already
// triangulated) and throws IoError with a message that does not repeat the file name: read_mesh() adds it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hskel/core/error.h"

namespace hskel::io_detail {

struct RawMesh {
  std::vector<double> positions;  // 3 per vertex
  std::vector<int> triangles;     // 3 per face, each index < positions.size() / 3
  // Repairs and oddities the reader noticed (e.g. "triangulated 12 polygons"), logged by read_mesh().
  std::vector<std::string> notes;

  int num_vertices() const { return static_cast<int>(positions.size() / 3); }
  int num_triangles() const { return static_cast<int>(triangles.size() / 3); }
};

[[noreturn]] inline void fail(const std::string& message) { throw IoError(message); }

// The whole file; IoError when it cannot be opened or read. Empty files are returned as "".
std::string read_file_bytes(const std::string& path);

// IoError unless `bytes` looks like text: no control bytes other than tab, CR, LF, VT, FF.
void require_text(std::string_view bytes, const char* format);

// A third-party error message made safe to show: control and non-ASCII bytes replaced by '?', trailing
// whitespace dropped, at most `max_length` characters.
std::string printable(const std::string& message, size_t max_length = 300);

// Locale-independent number parsing of a whole token (a leading '+' is accepted). False on failure.
bool parse_double(std::string_view token, double* out);
bool parse_int64(std::string_view token, int64_t* out);

// Splits a line at blanks (space, tab, CR, VT, FF), appending the tokens to `out` (cleared first).
void split_blanks(std::string_view line, std::vector<std::string_view>* out);

// Appends tokens[1..3] as a vertex position (OBJ `v`, STL `vertex` lines); IoError naming the line when there
// are fewer than three coordinates or one does not parse.
void append_position(const std::vector<std::string_view>& tokens, int line, std::vector<double>* positions);

// Iterates the lines of a text buffer (without their "\n" / "\r\n"), counting line numbers from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view* line);
  int line_number() const { return line_; }
  // Bytes not consumed yet.
  size_t remaining() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 0;
};

// Appends a fan triangulation (v0, vi, vi+1) of a polygon given by its vertex indices.
void append_fan(const int* polygon, int n, std::vector<int>* triangles);

RawMesh read_obj(std::string_view bytes);
RawMesh read_off(std::string_view bytes);
RawMesh read_stl(std::string_view bytes);
RawMesh read_ply(std::string_view bytes);
RawMesh read_gltf(const std::string& path, bool binary);
// False when the tinygltf symbols of this program resolve to another library's copy (libdraco bundles an
// incompatible one); *shadowing_library then names it and read_gltf() must not be called.
bool tinygltf_is_usable(std::string* shadowing_library);
RawMesh read_assimp(const std::string& path);

}  // namespace hskel::io_detail
