// Distances between shape signatures (paper §4.4), one matrix per descriptor:
//   nl, igc    NL / IGC of the harmonic field f (the paper's signature)
//   nl_igc     their combination: d_NL / m_NL + d_IGC / m_IGC, each divided by its mean over the distinct
//   pairs of
//              the collection, so that neither descriptor's units dominate (NL is a length ratio, IGC a
//              curvature times an area); the combined distances therefore depend on the collection they are
//              in
//   cf         the conformal-factor histogram (Ben-Chen & Gotsman, the baseline)
//   nl_cf, igc_cf  NL / IGC of the conformal factor (the paper's other field for NL and IGC)
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/signature/histogram_distance.h"
#include "hskel/signature/shape_signature.h"

namespace hskel {

enum class Descriptor { nl, igc, nl_igc, cf, nl_cf, igc_cf };
// "NL", "IGC", "NL+IGC", "CF", "NL(CF)", "IGC(CF)"
const char* to_string(Descriptor d);
// The inverse of to_string (case-insensitive); throws InvalidInput naming the known values.
Descriptor descriptor_from_string(const std::string& name);
// Every descriptor, in the order above.
std::vector<Descriptor> all_descriptors();

// The descriptor's histogram of one signature (nl_igc: none; throws InvalidInput).
const Eigen::VectorXd& descriptor_histogram(const ShapeSignature& s, Descriptor d);

// #S by #S symmetric distances, zero diagonal. Throws InvalidInput when the signatures were computed with
// different levels or bins.
Eigen::MatrixXd signature_distances(const std::vector<ShapeSignature>& signatures, Descriptor descriptor,
                                    HistogramDistance distance);

}  // namespace hskel
