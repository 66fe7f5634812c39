// Helpers shared by the format readers (see mesh_readers.h).
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "mesh_readers.h"

namespace hskel::io_detail {

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(std::string("cannot open the file: ") + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  // rdbuf() extraction sets failbit on an empty stream; only badbit means a read error.
  if (in.bad()) fail("read error");
  return std::move(content).str();
}

void require_text(std::string_view bytes, const char* format) {
  for (size_t i = 0; i < bytes.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\v' && c != '\f') {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "not a text %s file: binary byte 0x%02x at offset %zu (corrupt or wrong format)", format,
                    c, i);
      fail(buf);
    }
  }
}

std::string printable(const std::string& message, size_t max_length) {
  std::string out;
  for (char ch : message) {
    if (out.size() >= max_length) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(ch);
    out.push_back(c == '\n' || c == '\t' ? ' ' : (c < 0x20 || c >= 0x7f) ? '?' : ch);
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

bool parse_double(std::string_view token, double* out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, *out);
  if (r.ec == std::errc::result_out_of_range && r.ptr == end) {
    // 1e999 becomes +-Inf (then rejected as non-finite by the caller), 1e-999 becomes 0.
    const size_t e = token.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && e + 1 < token.size() && token[e + 1] == '-';
    *out = tiny ? 0.0 : (token.front() == '-' ? -HUGE_VAL : HUGE_VAL);
    return true;
  }
  return r.ec == std::errc() && r.ptr == end;
}

bool parse_int64(std::string_view token, int64_t* out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, *out);
  return r.ec == std::errc() && r.ptr == end;
}

void split_blanks(std::string_view line, std::vector<std::string_view>* out) {
  out->clear();
  size_t i = 0;
  const size_t n = line.size();
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  while (i < n) {
    while (i < n && blank(line[i])) ++i;
    const size_t b = i;
    while (i < n && !blank(line[i])) ++i;
    if (i > b) out->push_back(line.substr(b, i - b));
  }
}

bool LineReader::next(std::string_view* line) {
  if (pos_ >= text_.size()) return false;
  size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) end = text_.size();
  size_t stop = end;
  if (stop > pos_ && text_[stop - 1] == '\r') --stop;
  *line = text_.substr(pos_, stop - pos_);
  pos_ = end + 1;
  ++line_;
  return true;
}

void append_fan(const int* polygon, int n, std::vector<int>* triangles) {
  for (int i = 1; i + 1 < n; ++i) {
    triangles->push_back(polygon[0]);
    triangles->push_back(polygon[i]);
    triangles->push_back(polygon[i + 1]);
  }
}

void append_position(const std::vector<std::string_view>& tokens, int line, std::vector<double>* positions) {
  const std::string at = "line " + std::to_string(line) + ": ";
  if (tokens.size() < 4) fail(at + "vertex with fewer than 3 coordinates (truncated file?)");
  for (int k = 1; k <= 3; ++k) {
    double x;
    if (!parse_double(tokens[k], &x))
      fail(at + "cannot parse vertex coordinate '" + printable(std::string(tokens[k])) + "'");
    positions->push_back(x);
  }
}

}  // namespace hskel::io_detail
