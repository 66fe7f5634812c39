// PLY parser and the PLY mesh reader (see ply_parser.h).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "mesh_readers.h"
#include "ply_parser.h"

namespace hskel::io_detail {
namespace {

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

bool parse_type(std::string_view s, PlyType* t) {
  struct Name {
    const char* name;
    PlyType type;
  };
  static const Name names[] = {{"char", PlyType::i8},    {"int8", PlyType::i8},     {"uchar", PlyType::u8},
                               {"uint8", PlyType::u8},   {"short", PlyType::i16},   {"int16", PlyType::i16},
                               {"ushort", PlyType::u16}, {"uint16", PlyType::u16},  {"int", PlyType::i32},
                               {"int32", PlyType::i32},  {"uint", PlyType::u32},    {"uint32", PlyType::u32},
                               {"float", PlyType::f32},  {"float32", PlyType::f32}, {"double", PlyType::f64},
                               {"float64", PlyType::f64}};
  for (const Name& n : names)
    if (s == n.name) {
      *t = n.type;
      return true;
    }
  return false;
}

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::i8:
    case PlyType::u8:
      return 1;
    case PlyType::i16:
    case PlyType::u16:
      return 2;
    case PlyType::i32:
    case PlyType::u32:
    case PlyType::f32:
      return 4;
    case PlyType::f64:
      return 8;
  }
  return 0;
}

bool is_integer_type(PlyType t) { return t != PlyType::f32 && t != PlyType::f64; }

struct Property {
  std::string name;
  PlyType type = PlyType::f32;  // the entries' type for a list
  bool is_list = false;
  PlyType count_type = PlyType::u8;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, binary_le, binary_be };

// Reads the values of the body one at a time, in either encoding, failing cleanly at the end of the data.
class ValueReader {
 public:
  ValueReader(std::string_view body, Format format) : body_(body), format_(format) {}

  // `where` names the record for the message when the data ends early or a value is malformed.
  double read(PlyType t, const std::string& (*where)(const void*), const void* ctx) {
    if (format_ == Format::ascii) return read_ascii(t, where, ctx);
    const size_t n = type_size(t);
    if (pos_ + n > body_.size()) fail("file ends inside " + where(ctx) + " (truncated)");
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    const bool swap = (format_ == Format::binary_be) != host_big_endian();
    if (swap)
      for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case PlyType::i8:
        return static_cast<int8_t>(b[0]);
      case PlyType::u8:
        return b[0];
      case PlyType::i16: {
        int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::u16: {
        uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::i32: {
        int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::u32: {
        uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::f32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::f64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0.0;
  }

 private:
  static bool host_big_endian() {
    const uint16_t one = 1;
    unsigned char c;
    std::memcpy(&c, &one, 1);
    return c == 0;
  }

  double read_ascii(PlyType t, const std::string& (*where)(const void*), const void* ctx) {
    auto blank = [](char c) {
      return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
    };
    while (pos_ < body_.size() && blank(body_[pos_])) ++pos_;
    if (pos_ >= body_.size()) fail("file ends inside " + where(ctx) + " (truncated)");
    const size_t b = pos_;
    while (pos_ < body_.size() && !blank(body_[pos_])) ++pos_;
    const std::string_view token = body_.substr(b, pos_ - b);
    double v;
    if (!parse_double(token, &v))
      fail("cannot parse value '" + printable(std::string(token.substr(0, 40))) + "' in " + where(ctx) +
           " (truncated or corrupt file)");
    if (is_integer_type(t) && std::isfinite(v) && v != std::floor(v))
      fail("non-integer value '" + std::string(token) + "' for an integer property in " + where(ctx));
    return v;
  }

  std::string_view body_;
  Format format_;
  size_t pos_ = 0;
};

struct RecordContext {
  const Element* element;
  int64_t record;
  mutable std::string text;
};

const std::string& describe_record(const void* p) {
  const auto* c = static_cast<const RecordContext*>(p);
  c->text = "element '" + c->element->name + "' record " + std::to_string(c->record) + " of " +
            std::to_string(c->element->count);
  return c->text;
}

}  // namespace

PlyContent parse_ply(std::string_view bytes, bool all_vertex_properties, bool read_faces) {
  if (!(bytes.substr(0, 4) == "ply\n" || bytes.substr(0, 5) == "ply\r\n" || bytes.substr(0, 4) == "PLY\n" ||
        bytes.substr(0, 5) == "PLY\r\n"))
    fail("missing the 'ply' magic line: not a PLY file");

  // Header: text lines up to and including "end_header".
  size_t pos = 0;
  bool have_format = false, ended = false;
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::vector<std::string_view> tokens;
  int line_number = 0;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) break;
    std::string_view line = bytes.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    require_text(line, "PLY header");
    split_blanks(line, &tokens);
    const std::string at = "header line " + std::to_string(line_number) + ": ";
    if (line_number == 1 || tokens.empty()) continue;
    const std::string_view key = tokens[0];
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (tokens.size() < 2) fail(at + "incomplete format line");
      if (tokens[1] == "ascii")
        format = Format::ascii;
      else if (tokens[1] == "binary_little_endian")
        format = Format::binary_le;
      else if (tokens[1] == "binary_big_endian")
        format = Format::binary_be;
      else
        fail(at + "unknown format '" + printable(std::string(tokens[1])) + "'");
      have_format = true;
    } else if (key == "element") {
      int64_t count;
      if (tokens.size() < 3 || !parse_int64(tokens[2], &count) || count < 0)
        fail(at + "expected 'element <name> <count>'");
      elements.push_back({std::string(tokens[1]), count, {}});
    } else if (key == "property") {
      if (elements.empty()) fail(at + "property before any element");
      Property p;
      if (tokens.size() >= 5 && tokens[1] == "list") {
        p.is_list = true;
        if (!parse_type(tokens[2], &p.count_type) || !parse_type(tokens[3], &p.type) ||
            !is_integer_type(p.count_type))
          fail(at + "bad list property types");
        p.name = std::string(tokens[4]);
      } else if (tokens.size() >= 3 && tokens[1] != "list") {
        if (!parse_type(tokens[1], &p.type))
          fail(at + "unknown property type '" + printable(std::string(tokens[1])) + "'");
        p.name = std::string(tokens[2]);
      } else {
        fail(at + "malformed property line");
      }
      elements.back().properties.push_back(p);
    } else {
      fail(at + "unknown header keyword '" + printable(std::string(key.substr(0, 40))) + "'");
    }
  }
  if (!ended) fail("the header has no 'end_header' line (truncated, or not a PLY file)");
  if (!have_format) fail("the header has no 'format' line");
  const std::string_view body = bytes.substr(pos);

  // Lower bound on the body size implied by the header: each record holds at least its scalars and list
  // counts (binary bytes), or as many tokens, each at least one character plus a separator (ascii).
  {
    long double needed = 0;
    std::string summary;
    for (const Element& e : elements) {
      long double per = 0;
      for (const Property& p : e.properties)
        per += format == Format::ascii
                   ? 2.0L
                   : static_cast<long double>(type_size(p.is_list ? p.count_type : p.type));
      needed += per * static_cast<long double>(e.count);
      summary += (summary.empty() ? "" : ", ") + std::to_string(e.count) + " " + e.name;
    }
    if (format == Format::ascii && needed > 0) needed -= 1;
    if (needed > static_cast<long double>(body.size()))
      fail("header declares " + summary + " records (at least " +
           std::to_string(static_cast<uint64_t>(needed)) + " bytes of data) but only " +
           std::to_string(body.size()) + " bytes follow the header (truncated file)");
  }

  PlyContent out;
  ValueReader reader(body, format);
  bool have_vertices = false;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    if (is_vertex && have_vertices) fail("more than one 'vertex' element");
    if ((is_vertex || is_face) && e.count > INT32_MAX) fail("too many " + e.name + " records");
    // Which vertex property goes to which column (-1: skipped).
    std::vector<int> column(e.properties.size(), -1);
    int face_list = -1;
    if (is_vertex) {
      have_vertices = true;
      out.num_vertices = static_cast<int>(e.count);
      int xyz[3] = {-1, -1, -1};
      for (size_t i = 0; i < e.properties.size(); ++i) {
        const Property& p = e.properties[i];
        if (p.is_list) continue;
        for (int k = 0; k < 3; ++k)
          if (p.name == std::string(1, static_cast<char>('x' + k))) xyz[k] = static_cast<int>(i);
      }
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) fail("the vertex element lacks an x, y or z property");
      // x, y, z come first so that columns 0..2 are always the position.
      for (int k = 0; k < 3; ++k) {
        column[xyz[k]] = k;
        out.vertex_property_names.push_back(e.properties[xyz[k]].name);
      }
      if (all_vertex_properties)
        for (size_t i = 0; i < e.properties.size(); ++i)
          if (!e.properties[i].is_list && column[i] < 0) {
            column[i] = static_cast<int>(out.vertex_property_names.size());
            out.vertex_property_names.push_back(e.properties[i].name);
          }
      out.vertex_columns.assign(out.vertex_property_names.size(), std::vector<double>());
      for (auto& c : out.vertex_columns) c.reserve(static_cast<size_t>(e.count));
    }
    if (is_face) {
      out.has_face_element = true;
      for (size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].is_list &&
            (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
          face_list = static_cast<int>(i);
      if (face_list < 0) fail("the face element has no 'vertex_indices' list property");
      if (!is_integer_type(e.properties[face_list].type)) fail("face vertex indices are not integers");
    }

    RecordContext ctx{&e, 0, {}};
    for (int64_t r = 0; r < e.count; ++r) {
      ctx.record = r;
      for (size_t i = 0; i < e.properties.size(); ++i) {
        const Property& p = e.properties[i];
        if (!p.is_list) {
          const double v = reader.read(p.type, describe_record, &ctx);
          if (column[i] >= 0) out.vertex_columns[column[i]].push_back(v);
          continue;
        }
        const double count = reader.read(p.count_type, describe_record, &ctx);
        if (!(count >= 0) || count > static_cast<double>(body.size()))
          fail("invalid list length " + std::to_string(count) + " in " + describe_record(&ctx));
        const int n = static_cast<int>(count);
        for (int k = 0; k < n; ++k) {
          const double v = reader.read(p.type, describe_record, &ctx);
          if (static_cast<int>(i) != face_list) continue;
          if (!(v >= 0 && v <= INT32_MAX))
            fail("face vertex index " + std::to_string(static_cast<int64_t>(v)) + " is out of range in " +
                 describe_record(&ctx));
          if (read_faces) out.face_indices.push_back(static_cast<int>(v));
        }
        if (static_cast<int>(i) == face_list && read_faces)
          out.face_offsets.push_back(static_cast<int>(out.face_indices.size()));
      }
    }
  }
  if (!have_vertices) fail("no 'vertex' element");
  for (size_t k = 0; k < out.face_indices.size(); ++k)
    if (out.face_indices[k] >= out.num_vertices)
      fail("a face references vertex " + std::to_string(out.face_indices[k]) + " but the file has " +
           std::to_string(out.num_vertices) + " vertices");
  return out;
}

RawMesh read_ply(std::string_view bytes) {
  PlyContent ply = parse_ply(bytes, false, true);
  RawMesh out;
  out.positions.resize(3 * static_cast<size_t>(ply.num_vertices));
  for (int v = 0; v < ply.num_vertices; ++v)
    for (int k = 0; k < 3; ++k) out.positions[3 * v + k] = ply.vertex_columns[k][v];
  int polygons = 0;
  for (size_t p = 0; p + 1 < ply.face_offsets.size(); ++p) {
    const int n = ply.face_offsets[p + 1] - ply.face_offsets[p];
    if (n > 3) ++polygons;
    append_fan(ply.face_indices.data() + ply.face_offsets[p], n, &out.triangles);
  }
  if (polygons > 0)
    out.notes.push_back("triangulated " + std::to_string(polygons) + " polygon(s) with more than 3 vertices");
  out.notes.insert(out.notes.end(), ply.notes.begin(), ply.notes.end());
  return out;
}

}  // namespace hskel::io_detail
