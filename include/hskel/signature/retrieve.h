// Shape retrieval with the signatures of paper §4.4 on a labelled collection (paper Fig. 17): the signature
// of every shape, the distance matrix of every descriptor under every histogram distance, and the retrieval
// scores of each (retrieval_scores.h), written as a markdown table, JSON and precision/recall data for a
// plot.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"
#include "hskel/signature/histogram_distance.h"
#include "hskel/signature/retrieval_scores.h"
#include "hskel/signature/shape_signature.h"
#include "hskel/signature/signature_distances.h"

namespace hskel {

struct RetrievalOptions {
  ShapeSignatureOptions signature;
  // The distance of the headline rows (every distance is scored; this one is the table's first block and the
  // plot's) [hskel; measured: docs/tuning-log.md].
  HistogramDistance distance = HistogramDistance::l1;
  RetrievalScoreOptions scores;
  int threads = 0;  // signatures computed in parallel (0 = the hardware's threads)
  bool is_valid(std::string* why) const;
};

struct RetrievalRow {
  Descriptor descriptor = Descriptor::nl;
  HistogramDistance distance = HistogramDistance::l1;
  RetrievalScores scores;
};

struct RetrievalReport {
  std::vector<std::string> names;    // one per shape
  std::vector<std::string> classes;  // the class of each shape
  std::vector<ShapeSignature> signatures;
  std::vector<RetrievalRow> rows;  // every descriptor x distance, the default distance first
  HistogramDistance distance = HistogramDistance::l1;  // the default
  double seconds_signatures = 0.0;                     // wall time of all signatures
};

// Signatures of `meshes` (names and classes: one each) and the scores of every descriptor and distance.
// Progress: stage "signatures", one step per shape. Throws InvalidInput for invalid options, mismatched
// sizes, fewer than two shapes or no class with two shapes; a shape whose signature cannot be computed throws
// InvalidInput naming it.
RetrievalReport retrieve(const std::vector<Mesh>& meshes, const std::vector<std::string>& names,
                         const std::vector<std::string>& classes, const RetrievalOptions& options = {},
                         const Reporter& reporter = silent_reporter());

// The scores of the same signatures under other distances or descriptors (rows as in retrieve()).
std::vector<RetrievalRow> score_signatures(const std::vector<ShapeSignature>& signatures,
                                           const std::vector<std::string>& classes, HistogramDistance first,
                                           const RetrievalScoreOptions& options = {});

// The row of one descriptor and distance; throws InvalidInput when the report has none.
const RetrievalRow& find_row(const RetrievalReport& report, Descriptor descriptor,
                             HistogramDistance distance);

// One markdown table (descriptor, distance, NN, FT, ST, E, DCG; the default distance's rows first) followed
// by the collection's size and the mean time per shape.
std::string retrieval_markdown(const RetrievalReport& report);

// {"format":"hskel-retrieval","version":1, "shapes":[{name, class, faces, seconds}], "default_distance",
//  "rows":[{descriptor, distance, nearest_neighbour, first_tier, second_tier, e_measure, dcg, recall[],
//  precision[], per_query{...}}]} (docs/signature-format.md).
std::string retrieval_json(const RetrievalReport& report);

// Whitespace-separated columns for a plot: recall, then the precision of each descriptor under the default
// distance (a header line starting with '#' names them).
std::string precision_recall_table(const RetrievalReport& report);

// A gnuplot script that plots `table_file` (precision_recall_table) into the PNG `image_file`.
std::string precision_recall_gnuplot(const RetrievalReport& report, const std::string& table_file,
                                     const std::string& image_file);

}  // namespace hskel
