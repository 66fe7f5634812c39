#include "hskel/signature/retrieve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hskel/core/error.h"
#include "hskel/core/parallel_for.h"

namespace hskel {
namespace {

std::string fixed(double x, int digits = 3) {
  if (!std::isfinite(x)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json array_of(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(finite_or_null(x));
  return a;
}

}  // namespace

bool RetrievalOptions::is_valid(std::string* why) const {
  std::string sub;
  if (!signature.is_valid(&sub)) {
    if (why) *why = "signature: " + sub;
    return false;
  }
  if (threads < 0) {
    if (why) *why = "threads must be >= 0";
    return false;
  }
  return true;
}

std::vector<RetrievalRow> score_signatures(const std::vector<ShapeSignature>& signatures,
                                           const std::vector<std::string>& classes, HistogramDistance first,
                                           const RetrievalScoreOptions& options) {
  const std::vector<int> labels = class_ids(classes);
  std::vector<HistogramDistance> order{first};
  for (HistogramDistance d : all_histogram_distances())
    if (d != first) order.push_back(d);
  std::vector<RetrievalRow> rows;
  for (HistogramDistance d : order)
    for (Descriptor c : all_descriptors()) {
      RetrievalRow row;
      row.descriptor = c;
      row.distance = d;
      row.scores = retrieval_scores(signature_distances(signatures, c, d), labels, options);
      rows.push_back(std::move(row));
    }
  return rows;
}

RetrievalReport retrieve(const std::vector<Mesh>& meshes, const std::vector<std::string>& names,
                         const std::vector<std::string>& classes, const RetrievalOptions& options,
                         const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("retrieval options: " + why);
  const size_t n = meshes.size();
  if (names.size() != n || classes.size() != n)
    throw InvalidInput("retrieve: " + std::to_string(n) + " meshes, " + std::to_string(names.size()) +
                       " names and " + std::to_string(classes.size()) + " classes");
  if (n < 2) throw InvalidInput("retrieve: at least two shapes are needed");
  RetrievalReport r;
  r.names = names;
  r.classes = classes;
  r.distance = options.distance;
  r.signatures.resize(n);
  std::vector<std::string> errors(n);
  const auto t0 = std::chrono::steady_clock::now();
  // Workers do not call the reporter (it need not be thread-safe): errors are collected and thrown
  // afterwards.
  parallel_for(static_cast<int>(n), options.threads, [&](int i) {
    try {
      r.signatures[i] = shape_signature(meshes[i], options.signature);
    } catch (const Error& e) {
      errors[i] = e.what();
    }
  });
  r.seconds_signatures = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (size_t i = 0; i < n; ++i) {
    if (!errors[i].empty()) throw InvalidInput("signature of " + names[i] + ": " + errors[i]);
    if (r.signatures[i].dropped_components > 0)
      reporter.warn(names[i] + ": " + std::to_string(r.signatures[i].dropped_components) +
                    " small components left out of the signature");
    reporter.debug(names[i] + ": " + std::to_string(r.signatures[i].faces) + " faces, " +
                   fixed(r.signatures[i].seconds_total) + " s; source " + r.signatures[i].source_reason);
  }
  reporter.progress("signatures", 1.0);
  r.rows = score_signatures(r.signatures, classes, options.distance, options.scores);
  return r;
}

const RetrievalRow& find_row(const RetrievalReport& report, Descriptor descriptor,
                             HistogramDistance distance) {
  for (const RetrievalRow& row : report.rows)
    if (row.descriptor == descriptor && row.distance == distance) return row;
  throw InvalidInput(std::string("the retrieval report has no row for ") + to_string(descriptor) + " under " +
                     to_string(distance));
}

std::string retrieval_markdown(const RetrievalReport& r) {
  std::ostringstream out;
  out << "| descriptor | distance | NN | FT | ST | E | DCG |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const RetrievalRow& row : r.rows) {
    const RetrievalScores& s = row.scores;
    const bool first = row.distance == r.distance;
    const std::string b = first ? "**" : "";
    out << "| " << b << to_string(row.descriptor) << b << " | " << to_string(row.distance) << " | "
        << fixed(s.nearest_neighbour) << " | " << fixed(s.first_tier) << " | " << fixed(s.second_tier)
        << " | " << fixed(s.e_measure) << " | " << fixed(s.dcg) << " |\n";
  }
  std::vector<std::string> distinct;
  for (const auto& c : r.classes)
    if (std::find(distinct.begin(), distinct.end(), c) == distinct.end()) distinct.push_back(c);
  double seconds = 0.0, faces = 0.0;
  for (const auto& s : r.signatures) seconds += s.seconds_total, faces += s.faces;
  const double n = static_cast<double>(r.signatures.size());
  out << "\n"
      << r.signatures.size() << " shapes in " << distinct.size() << " classes; " << fixed(faces / n, 0)
      << " triangles and " << fixed(seconds / n) << " s per shape on average ("
      << fixed(r.seconds_signatures, 1)
      << " s wall time for all signatures). NN nearest neighbour, FT / ST first / second tier, E the "
         "E-measure "
         "of the first 32, DCG normalised; bold: the default distance.\n";
  return out.str();
}

std::string retrieval_json(const RetrievalReport& r) {
  nlohmann::json j;
  j["format"] = "hskel-retrieval";
  j["version"] = 1;
  j["default_distance"] = to_string(r.distance);
  j["seconds_signatures"] = r.seconds_signatures;
  nlohmann::json shapes = nlohmann::json::array();
  for (size_t i = 0; i < r.signatures.size(); ++i) {
    const ShapeSignature& s = r.signatures[i];
    shapes.push_back({{"name", r.names[i]},
                      {"class", r.classes[i]},
                      {"vertices", s.vertices},
                      {"faces", s.faces},
                      {"seconds", s.seconds_total},
                      {"source", s.source},
                      {"extremities", s.extremities.size()}});
  }
  j["shapes"] = shapes;
  nlohmann::json rows = nlohmann::json::array();
  for (const RetrievalRow& row : r.rows) {
    const RetrievalScores& s = row.scores;
    rows.push_back({{"descriptor", to_string(row.descriptor)},
                    {"distance", to_string(row.distance)},
                    {"nearest_neighbour", s.nearest_neighbour},
                    {"first_tier", s.first_tier},
                    {"second_tier", s.second_tier},
                    {"e_measure", s.e_measure},
                    {"dcg", s.dcg},
                    {"queries", s.queries},
                    {"recall", s.recall},
                    {"precision", s.precision},
                    {"per_query",
                     {{"nearest_neighbour", array_of(s.query_nearest_neighbour)},
                      {"first_tier", array_of(s.query_first_tier)},
                      {"second_tier", array_of(s.query_second_tier)},
                      {"e_measure", array_of(s.query_e_measure)},
                      {"dcg", array_of(s.query_dcg)}}}});
  }
  j["rows"] = rows;
  return j.dump(1) + "\n";
}

std::string precision_recall_table(const RetrievalReport& r) {
  std::vector<const RetrievalRow*> rows;
  for (const RetrievalRow& row : r.rows)
    if (row.distance == r.distance) rows.push_back(&row);
  std::ostringstream out;
  out << "# recall";
  for (const auto* row : rows) out << ' ' << to_string(row->descriptor);
  out << "\n";
  if (rows.empty()) return out.str();
  for (size_t k = 0; k < rows[0]->scores.recall.size(); ++k) {
    out << fixed(rows[0]->scores.recall[k], 4);
    for (const auto* row : rows) out << ' ' << fixed(row->scores.precision[k], 4);
    out << "\n";
  }
  return out.str();
}

std::string precision_recall_gnuplot(const RetrievalReport& r, const std::string& table_file,
                                     const std::string& image_file) {
  std::vector<const RetrievalRow*> rows;
  for (const RetrievalRow& row : r.rows)
    if (row.distance == r.distance) rows.push_back(&row);
  std::ostringstream out;
  out << "set terminal pngcairo size 800,600 noenhanced\n"
      << "set output '" << image_file << "'\n"
      << "set title 'Precision / recall, " << r.signatures.size() << " shapes, " << to_string(r.distance)
      << " distance'\n"
      << "set xlabel 'recall'\nset ylabel 'precision'\nset xrange [0:1]\nset yrange [0:1.05]\nset grid\n"
      << "set key bottom left\n";
  out << "plot ";
  for (size_t k = 0; k < rows.size(); ++k)
    out << (k ? ", \\\n     " : "") << "'" << table_file << "' using 1:" << k + 2
        << " with linespoints lw 2 title '" << to_string(rows[k]->descriptor) << "'";
  out << "\n";
  return out.str();
}

}  // namespace hskel
