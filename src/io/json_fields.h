// Internal to src/io: typed reading of a JSON document's fields, for the readers of hskel's JSON files
// (read_skeleton.cpp, extract_options_json.cpp). Every failure is an IoError naming the file and the field as
// a dotted path ("FILE: joints[3].parent: expected an integer, got string").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hskel::io_detail {

// Where a value sits in a file, for messages.
class JsonPlace {
 public:
  explicit JsonPlace(std::string file, std::string path = "")
      : file_(std::move(file)), path_(std::move(path)) {}
  JsonPlace operator/(const std::string& key) const {
    return JsonPlace(file_, path_.empty() ? key : path_ + "." + key);
  }
  JsonPlace operator[](size_t i) const { return JsonPlace(file_, path_ + "[" + std::to_string(i) + "]"); }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  // Throws IoError "FILE: PATH: what".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string file_, path_;
};

// object[key], where `object` sits at `place`: IoError when `object` is not an object or has no `key`.
const nlohmann::json& member(const nlohmann::json& object, const JsonPlace& place, const std::string& key);
// The same, or nullptr when `key` is absent.
const nlohmann::json* optional_member(const nlohmann::json& object, const JsonPlace& place,
                                      const std::string& key);
// `v` as an array (IoError otherwise); with `size` >= 0, of exactly that many elements.
const nlohmann::json& array(const nlohmann::json& v, const JsonPlace& place, long size = -1);

// `v`, at `place`, read into `out`; IoError when it has another type (an integer for int, any number for
// double, true/false for bool, a string, an array of those for a vector).
void read(const nlohmann::json& v, const JsonPlace& place, int& out);
void read(const nlohmann::json& v, const JsonPlace& place, double& out);
void read(const nlohmann::json& v, const JsonPlace& place, bool& out);
void read(const nlohmann::json& v, const JsonPlace& place, std::string& out);
void read(const nlohmann::json& v, const JsonPlace& place, std::vector<int>& out);
void read(const nlohmann::json& v, const JsonPlace& place, std::vector<double>& out);
void read(const nlohmann::json& v, const JsonPlace& place, std::vector<std::string>& out);

// member(object, place, key) read into `out`.
template <class T>
void read_member(const nlohmann::json& object, const JsonPlace& place, const std::string& key, T& out) {
  read(member(object, place, key), place / key, out);
}

}  // namespace hskel::io_detail
