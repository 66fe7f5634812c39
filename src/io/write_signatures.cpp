#include "hskel/io/write_signatures.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hskel/core/error.h"

namespace hskel {
namespace {

void check_counts(const std::vector<std::string>& names, const std::vector<ShapeSignature>& s) {
  if (names.size() != s.size())
    throw InvalidInput("signature files: " + std::to_string(names.size()) + " names for " +
                       std::to_string(s.size()) + " signatures");
}

std::vector<double> to_vector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

Eigen::VectorXd bin_centres(const ShapeSignature& s) {
  const int b = static_cast<int>(s.cf.size());
  Eigen::VectorXd c(b);
  for (int k = 0; k < b; ++k) c[k] = -s.cf_range + 2.0 * s.cf_range * (k + 0.5) / b;
  return c;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw IoError(path + ": cannot open for writing");
  out << text;
  out.close();
  if (!out) throw IoError(path + ": write failed (disk full?)");
}

}  // namespace

std::string signatures_json(const std::vector<std::string>& names,
                            const std::vector<ShapeSignature>& signatures, const ShapeSignatureOptions& o) {
  check_counts(names, signatures);
  nlohmann::json j;
  j["format"] = "hskel-signature";
  j["version"] = 1;
  j["options"] = {{"constraints", to_string(o.field.constraints)},
                  {"centre_samples", o.field.centre_samples},
                  {"levels", o.isocurves.levels},
                  {"length_scale", to_string(o.isocurves.length_scale)},
                  {"curvature_smoothing", o.curvature_smoothing},
                  {"cf_bins", o.cf_bins},
                  {"cf_range", o.cf_range}};
  nlohmann::json shapes = nlohmann::json::array();
  for (size_t i = 0; i < signatures.size(); ++i) {
    const ShapeSignature& s = signatures[i];
    nlohmann::json extremities = nlohmann::json::array();
    for (size_t k = 0; k < s.extremities.size(); ++k)
      extremities.push_back({{"vertex", s.extremities[k]}, {"value", s.extremity_values[k]}});
    shapes.push_back({{"name", names[i]},
                      {"vertices", s.vertices},
                      {"faces", s.faces},
                      {"area", s.area},
                      {"dropped_components", s.dropped_components},
                      {"constraints", to_string(s.constraints)},
                      {"source", s.source},
                      {"source_reason", s.source_reason},
                      {"extremities", extremities},
                      {"length_scale", s.harmonic.length_scale},
                      {"seconds",
                       {{"geometry", s.seconds_geometry},
                        {"field", s.seconds_field},
                        {"conformal", s.seconds_conformal},
                        {"histograms", s.seconds_histograms},
                        {"total", s.seconds_total}}},
                      {"isovalues", to_vector(s.harmonic.isovalues)},
                      {"nl", to_vector(s.harmonic.nl)},
                      {"igc", to_vector(s.harmonic.igc)},
                      {"conformal_factor",
                       {{"range", s.cf_range},
                        {"min", s.cf_min},
                        {"max", s.cf_max},
                        {"bin_centres", to_vector(bin_centres(s))},
                        {"histogram", to_vector(s.cf)},
                        {"nl", to_vector(s.conformal.nl)},
                        {"igc", to_vector(s.conformal.igc)}}}});
  }
  j["shapes"] = shapes;
  return j.dump(1) + "\n";
}

std::string signatures_csv(const std::vector<std::string>& names,
                           const std::vector<ShapeSignature>& signatures) {
  check_counts(names, signatures);
  std::ostringstream out;
  out << "name,descriptor,bin,x,value\n";
  char buf[128];
  auto rows = [&](const std::string& name, const char* descriptor, const Eigen::VectorXd& x,
                  const Eigen::VectorXd& v) {
    for (int k = 0; k < v.size(); ++k) {
      std::snprintf(buf, sizeof buf, ",%s,%d,%.9g,%.9g\n", descriptor, k, x[k], v[k]);
      out << name << buf;
    }
  };
  for (size_t i = 0; i < signatures.size(); ++i) {
    const ShapeSignature& s = signatures[i];
    // A name with a comma or a quote is quoted (RFC 4180).
    std::string name = names[i];
    if (name.find_first_of(",\"\n") != std::string::npos) {
      std::string q = "\"";
      for (char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      name = q + "\"";
    }
    rows(name, "NL", s.harmonic.isovalues, s.harmonic.nl);
    rows(name, "IGC", s.harmonic.isovalues, s.harmonic.igc);
    rows(name, "CF", bin_centres(s), s.cf);
    rows(name, "NL(CF)", s.conformal.isovalues, s.conformal.nl);
    rows(name, "IGC(CF)", s.conformal.isovalues, s.conformal.igc);
  }
  return out.str();
}

void write_signatures(const std::string& json_path, const std::string& csv_path,
                      const std::vector<std::string>& names, const std::vector<ShapeSignature>& signatures,
                      const ShapeSignatureOptions& options) {
  write_file(json_path, signatures_json(names, signatures, options));
  write_file(csv_path, signatures_csv(names, signatures));
}

}  // namespace hskel
