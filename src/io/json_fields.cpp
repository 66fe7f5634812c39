#include "json_fields.h"

#include <limits>

#include "hskel/core/error.h"

namespace hskel::io_detail {
namespace {

using nlohmann::json;

[[noreturn]] void wrong_type(const json& v, const JsonPlace& place, const char* expected) {
  place.fail(std::string("expected ") + expected + ", got " + v.type_name());
}

template <class T>
void read_array(const json& v, const JsonPlace& place, std::vector<T>& out) {
  const json& a = array(v, place);
  std::vector<T> values(a.size());
  for (size_t i = 0; i < a.size(); ++i) read(a[i], place[i], values[i]);
  out = std::move(values);
}

}  // namespace

void JsonPlace::fail(const std::string& what) const {
  throw IoError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
}

const json* optional_member(const json& object, const JsonPlace& place, const std::string& key) {
  if (!object.is_object()) wrong_type(object, place, "an object");
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const json& member(const json& object, const JsonPlace& place, const std::string& key) {
  const json* v = optional_member(object, place, key);
  if (!v) (place / key).fail("missing");
  return *v;
}

const json& array(const json& v, const JsonPlace& place, long size) {
  if (!v.is_array()) wrong_type(v, place, "an array");
  if (size >= 0 && static_cast<long>(v.size()) != size)
    place.fail(std::to_string(v.size()) + " entries where " + std::to_string(size) + " are expected");
  return v;
}

void read(const json& v, const JsonPlace& place, int& out) {
  if (!v.is_number_integer()) wrong_type(v, place, "an integer");
  const bool in_range =
      v.is_number_unsigned()
          ? v.get<unsigned long long>() <= static_cast<unsigned long long>(std::numeric_limits<int>::max())
          : v.get<long long>() >= std::numeric_limits<int>::min() &&
                v.get<long long>() <= std::numeric_limits<int>::max();
  if (!in_range) place.fail("integer out of range");
  out = v.get<int>();
}

void read(const json& v, const JsonPlace& place, double& out) {
  if (!v.is_number()) wrong_type(v, place, "a number");
  out = v.get<double>();
}

void read(const json& v, const JsonPlace& place, bool& out) {
  if (!v.is_boolean()) wrong_type(v, place, "true or false");
  out = v.get<bool>();
}

void read(const json& v, const JsonPlace& place, std::string& out) {
  if (!v.is_string()) wrong_type(v, place, "a string");
  out = v.get<std::string>();
}

void read(const json& v, const JsonPlace& place, std::vector<int>& out) { read_array(v, place, out); }
void read(const json& v, const JsonPlace& place, std::vector<double>& out) { read_array(v, place, out); }
void read(const json& v, const JsonPlace& place, std::vector<std::string>& out) { read_array(v, place, out); }

}  // namespace hskel::io_detail
