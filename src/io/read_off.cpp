// Object File Format reader (OFF, COFF, NOFF, CNOFF, STOFF and combinations; ascii only): a header line,
// the counts "#V #F #E", #V vertex lines (extra colour/normal/texture columns ignored) and #F face lines
// "n i0 ... i(n-1)" (trailing colour ignored). `#` starts a comment.
#include <cstdint>
#include <string>

#include "mesh_readers.h"

namespace hskel::io_detail {
namespace {

std::string at_line(int line) { return "line " + std::to_string(line) + ": "; }

// Next line with at least one token after comment removal; false at the end of the file.
bool next_tokens(LineReader* lines, std::vector<std::string_view>* tokens) {
  std::string_view line;
  while (lines->next(&line)) {
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    split_blanks(line, tokens);
    if (!tokens->empty()) return true;
  }
  return false;
}

}  // namespace

RawMesh read_off(std::string_view bytes) {
  require_text(bytes, "OFF");
  LineReader lines(bytes);
  std::vector<std::string_view> tokens;
  if (!next_tokens(&lines, &tokens)) fail("no content: not an OFF file");

  const std::string_view key = tokens[0];
  const size_t off_pos = key.rfind("OFF");
  if (off_pos == std::string_view::npos || off_pos + 3 != key.size() ||
      key.substr(0, off_pos).find_first_not_of("STCN") != std::string_view::npos)
    fail("missing 'OFF' header keyword: not an OFF file");
  if (tokens.size() > 1 && tokens[1] == "BINARY") fail("binary OFF is not supported");

  // The counts are on the header line after the keyword or on the next line.
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (counts.empty()) {
    if (!next_tokens(&lines, &tokens)) fail("file ends before the vertex/face counts (truncated)");
    counts = tokens;
  }
  int64_t nv = -1, nf = -1;
  if (counts.size() < 2 || !parse_int64(counts[0], &nv) || !parse_int64(counts[1], &nf) || nv < 0 || nf < 0)
    fail(at_line(lines.line_number()) + "expected the counts '#vertices #faces #edges'");
  // Each record needs at least two bytes, so larger counts cannot be honest (and must not be allocated).
  if (static_cast<uint64_t>(nv) + static_cast<uint64_t>(nf) > lines.remaining() / 2 + 1 || nv > INT32_MAX)
    fail("header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
         " faces but only " + std::to_string(lines.remaining()) + " bytes follow (truncated file)");

  RawMesh out;
  out.positions.reserve(3 * static_cast<size_t>(nv));
  for (int64_t v = 0; v < nv; ++v) {
    if (!next_tokens(&lines, &tokens))
      fail("file ends after " + std::to_string(v) + " of " + std::to_string(nv) + " vertices (truncated)");
    if (tokens.size() < 3)
      fail(at_line(lines.line_number()) + "vertex with fewer than 3 coordinates (truncated file?)");
    for (int k = 0; k < 3; ++k) {
      double x;
      if (!parse_double(tokens[k], &x))
        fail(at_line(lines.line_number()) + "cannot parse vertex coordinate '" +
             printable(std::string(tokens[k])) + "'");
      out.positions.push_back(x);
    }
  }
  std::vector<int> polygon;
  int polygons = 0;
  for (int64_t f = 0; f < nf; ++f) {
    if (!next_tokens(&lines, &tokens))
      fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces (truncated)");
    int64_t n;
    if (!parse_int64(tokens[0], &n) || n < 1)
      fail(at_line(lines.line_number()) + "cannot parse the face's vertex count '" +
           printable(std::string(tokens[0])) + "'");
    if (static_cast<int64_t>(tokens.size()) < n + 1)
      fail(at_line(lines.line_number()) + "face lists fewer than its " + std::to_string(n) +
           " vertices (truncated file?)");
    polygon.clear();
    for (int64_t k = 1; k <= n; ++k) {
      int64_t i;
      if (!parse_int64(tokens[k], &i))
        fail(at_line(lines.line_number()) + "cannot parse face vertex '" + printable(std::string(tokens[k])) +
             "'");
      if (i < 0 || i >= nv)
        fail(at_line(lines.line_number()) + "face references vertex " + std::to_string(i) +
             " but the file has " + std::to_string(nv) + " vertices");
      polygon.push_back(static_cast<int>(i));
    }
    // Points and segments carry no surface; they are not an error in OFF.
    if (n > 3) ++polygons;
    append_fan(polygon.data(), static_cast<int>(polygon.size()), &out.triangles);
  }
  if (polygons > 0)
    out.notes.push_back("triangulated " + std::to_string(polygons) + " polygon(s) with more than 3 vertices");
  return out;
}

}  // namespace hskel::io_detail
