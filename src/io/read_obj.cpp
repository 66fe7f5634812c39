// Wavefront OBJ reader: `v` positions and `f` faces (indices `i`, `i/t`, `i//n`, `i/t/n`, negative =
// relative). Texture and normal indices are ignored on purpose, so per-corner attributes never split a
// vertex, and vertices keep their file order (per-vertex data such as skinning weights refers to it).
#include <cstdint>
#include <string>

#include "mesh_readers.h"

namespace hskel::io_detail {
namespace {

bool is_ignored_statement(std::string_view k) {
  static const char* const known[] = {
      "vt",     "vn",         "vp",        "l",     "p",     "g",    "o",    "s",     "mtllib",   "usemtl",
      "usemap", "maplib",     "cstype",    "deg",   "bmat",  "step", "curv", "curv2", "surf",     "parm",
      "trim",   "hole",       "scrv",      "sp",    "end",   "con",  "mg",   "bevel", "c_interp", "d_interp",
      "lod",    "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh",  "vc",    "vcolor"};
  for (const char* s : known)
    if (k == s) return true;
  return false;
}

std::string at_line(int line) { return "line " + std::to_string(line) + ": "; }

}  // namespace

RawMesh read_obj(std::string_view bytes) {
  require_text(bytes, "OBJ");
  RawMesh out;
  std::vector<std::string_view> tokens;
  std::vector<int> polygon;
  // Positive indices may refer to vertices defined further down, so they are checked at the end against
  // the largest one seen (and its line, for the message).
  int64_t max_index = -1;
  int max_index_line = 0;
  int polygons = 0, unknown = 0, unknown_line = 0;
  LineReader lines(bytes);
  std::string_view line;
  while (lines.next(&line)) {
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    split_blanks(line, &tokens);
    if (tokens.empty()) continue;
    const std::string_view key = tokens[0];
    if (key == "v") {
      append_position(tokens, lines.line_number(), &out.positions);
    } else if (key == "f" || key == "fo") {
      if (tokens.size() < 4)
        fail(at_line(lines.line_number()) + "face with fewer than 3 vertices (truncated file?)");
      polygon.clear();
      const int64_t defined = static_cast<int64_t>(out.positions.size() / 3);
      for (size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view t = tokens[k];
        int64_t i;
        if (!parse_int64(t.substr(0, t.find('/')), &i) || i == 0)
          fail(at_line(lines.line_number()) + "cannot parse face vertex '" + printable(std::string(t)) + "'");
        if (i < 0) {
          i += defined;  // -1 is the last vertex defined so far
          if (i < 0)
            fail(at_line(lines.line_number()) + "face references relative vertex " +
                 printable(std::string(t)) + " but only " + std::to_string(defined) +
                 " vertices are defined before it");
        } else {
          --i;
          if (i > max_index) {
            max_index = i;
            max_index_line = lines.line_number();
          }
        }
        if (i > INT32_MAX) fail(at_line(lines.line_number()) + "vertex index too large");
        polygon.push_back(static_cast<int>(i));
      }
      if (polygon.size() > 3) ++polygons;
      append_fan(polygon.data(), static_cast<int>(polygon.size()), &out.triangles);
    } else if (!is_ignored_statement(key)) {
      if (unknown++ == 0) unknown_line = lines.line_number();
    }
  }
  const int64_t nv = static_cast<int64_t>(out.positions.size() / 3);
  if (nv == 0) fail("no vertex ('v') lines: not an OBJ file or truncated");
  if (max_index >= nv)
    fail(at_line(max_index_line) + "face references vertex " + std::to_string(max_index + 1) +
         " but the file defines only " + std::to_string(nv) + " vertices (truncated file?)");
  if (polygons > 0)
    out.notes.push_back("triangulated " + std::to_string(polygons) + " polygon(s) with more than 3 vertices");
  if (unknown > 0)
    out.notes.push_back("ignored " + std::to_string(unknown) +
                        " line(s) with unknown OBJ statements (first at line " +
                        std::to_string(unknown_line) + ")");
  return out;
}

}  // namespace hskel::io_detail
