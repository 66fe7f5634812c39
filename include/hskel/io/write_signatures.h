// Shape signatures (hskel/signature/shape_signature.h) as files, the format of `hskel signature` (documented
// in docs/signature-format.md):
//   JSON  {"format":"hskel-signature","version":1,"options":{...},"shapes":[{"name", "vertices", "faces",
//   "area",
//         "dropped_components", "constraints", "source", "source_reason", "extremities":[{vertex, value}],
//         "seconds":{...}, "isovalues":[n], "nl":[n], "igc":[n], "conformal_factor":{"range", "min", "max",
//         "bin_centres":[b], "histogram":[b], "nl":[n], "igc":[n]}}]}
//   CSV   one row per shape, descriptor and bin: name,descriptor,bin,x,value (descriptor NL, IGC, CF, NL(CF),
//         IGC(CF); x the isovalue, or the bin's centre for CF)
#pragma once

#include <string>
#include <vector>

#include "hskel/signature/shape_signature.h"

namespace hskel {

// The JSON text; names: one per signature. Throws InvalidInput when the counts differ.
std::string signatures_json(const std::vector<std::string>& names,
                            const std::vector<ShapeSignature>& signatures,
                            const ShapeSignatureOptions& options);
// The CSV text, with a header line. Throws InvalidInput when the counts differ.
std::string signatures_csv(const std::vector<std::string>& names,
                           const std::vector<ShapeSignature>& signatures);

// Both written to files. Throws IoError naming the file when it cannot be written.
void write_signatures(const std::string& json_path, const std::string& csv_path,
                      const std::vector<std::string>& names, const std::vector<ShapeSignature>& signatures,
                      const ShapeSignatureOptions& options);

}  // namespace hskel
