// STL reader, binary and ascii. STL stores every triangle with its own three corners (a triangle soup), so
// the result is unindexed and relies on read_mesh()'s welding. Binary is recognised by its exact size
// 84 + 50 x (triangle count in the header), even when the 80-byte header starts with "solid" as some
// exporters write; anything else starting with "solid" is parsed as ascii.
#include <cstdint>
#include <cstring>
#include <string>

#include "mesh_readers.h"

namespace hskel::io_detail {
namespace {

uint32_t le_u32(const unsigned char* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

float le_f32(const unsigned char* p) {
  const uint32_t u = le_u32(p);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

RawMesh read_binary(std::string_view bytes, uint32_t n) {
  RawMesh out;
  out.positions.reserve(9 * static_cast<size_t>(n));
  out.triangles.reserve(3 * static_cast<size_t>(n));
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + 84;
  for (uint32_t t = 0; t < n; ++t, p += 50) {
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) out.positions.push_back(le_f32(p + 12 + 12 * c + 4 * k));
      out.triangles.push_back(static_cast<int>(3 * t + c));
    }
  }
  return out;
}

std::string at_line(int line) { return "line " + std::to_string(line) + ": "; }

RawMesh read_ascii(std::string_view bytes) {
  require_text(bytes, "ascii STL");
  RawMesh out;
  LineReader lines(bytes);
  std::string_view line;
  std::vector<std::string_view> tokens;
  enum class State { outside, solid, facet, loop } state = State::outside;
  int loop_start = 0;  // first vertex of the current loop
  int polygons = 0;
  std::vector<int> polygon;
  while (lines.next(&line)) {
    split_blanks(line, &tokens);
    if (tokens.empty()) continue;
    const std::string_view key = tokens[0];
    auto unexpected = [&]() {
      fail(at_line(lines.line_number()) + "unexpected '" + printable(std::string(key)) +
           "' (not a valid ascii STL)");
    };
    switch (state) {
      case State::outside:
        if (key != "solid") unexpected();
        state = State::solid;
        break;
      case State::solid:
        if (key == "endsolid") {
          state = State::outside;
        } else if (key == "facet") {
          state = State::facet;
        } else {
          unexpected();
        }
        break;
      case State::facet:
        if (key == "outer" && tokens.size() >= 2 && tokens[1] == "loop") {
          state = State::loop;
          loop_start = out.num_vertices();
        } else if (key == "endfacet") {
          state = State::solid;
        } else {
          unexpected();
        }
        break;
      case State::loop:
        if (key == "vertex") {
          append_position(tokens, lines.line_number(), &out.positions);
        } else if (key == "endloop") {
          const int n = out.num_vertices() - loop_start;
          if (n < 3) fail(at_line(lines.line_number()) + "facet with fewer than 3 vertices");
          if (n > 3) ++polygons;
          polygon.resize(n);
          for (int i = 0; i < n; ++i) polygon[i] = loop_start + i;
          append_fan(polygon.data(), n, &out.triangles);
          state = State::facet;
        } else {
          unexpected();
        }
        break;
    }
  }
  if (state != State::outside)
    fail("file ends inside a " + std::string(state == State::solid ? "solid (no 'endsolid')" : "facet") +
         ": truncated");
  if (polygons > 0)
    out.notes.push_back("triangulated " + std::to_string(polygons) + " facet(s) with more than 3 vertices");
  return out;
}

}  // namespace

RawMesh read_stl(std::string_view bytes) {
  if (bytes.size() >= 84) {
    const uint64_t n = le_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
    if (84 + 50 * n == bytes.size()) return read_binary(bytes, static_cast<uint32_t>(n));
  }
  const size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && bytes.substr(first, 5) == "solid") {
    // A binary file whose header starts with "solid" but whose size does not match is reported as binary.
    if (bytes.find('\0') == std::string_view::npos) return read_ascii(bytes);
  }
  if (bytes.size() < 84)
    fail("only " + std::to_string(bytes.size()) +
         " bytes: too small for a binary STL (84-byte header) and not an ascii STL ('solid ...')");
  const uint64_t n = le_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
  fail("binary STL header declares " + std::to_string(n) + " triangles, which needs " +
       std::to_string(84 + 50 * n) + " bytes, but the file has " + std::to_string(bytes.size()) +
       " (truncated, or not an STL file)");
}

}  // namespace hskel::io_detail
