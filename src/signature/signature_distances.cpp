#include "hskel/signature/signature_distances.h"

#include <algorithm>
#include <cctype>

#include "hskel/core/error.h"

namespace hskel {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Eigen::MatrixXd pairwise(const std::vector<ShapeSignature>& s, Descriptor d, HistogramDistance distance) {
  const int n = static_cast<int>(s.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      D(i, j) = D(j, i) =
          histogram_distance(descriptor_histogram(s[i], d), descriptor_histogram(s[j], d), distance);
  return D;
}

// D over the mean of its off-diagonal entries (unchanged when they are all zero).
Eigen::MatrixXd over_mean(Eigen::MatrixXd D) {
  const int n = static_cast<int>(D.rows());
  if (n < 2) return D;
  const double mean = D.sum() / (static_cast<double>(n) * (n - 1));
  if (mean > 0.0) D /= mean;
  return D;
}

}  // namespace

const char* to_string(Descriptor d) {
  switch (d) {
    case Descriptor::nl:
      return "NL";
    case Descriptor::igc:
      return "IGC";
    case Descriptor::nl_igc:
      return "NL+IGC";
    case Descriptor::cf:
      return "CF";
    case Descriptor::nl_cf:
      return "NL(CF)";
    case Descriptor::igc_cf:
      return "IGC(CF)";
  }
  return "?";
}

Descriptor descriptor_from_string(const std::string& name) {
  for (Descriptor d : all_descriptors())
    if (lower(name) == lower(to_string(d))) return d;
  throw InvalidInput("unknown descriptor '" + name + "' (known: NL, IGC, NL+IGC, CF, NL(CF), IGC(CF))");
}

std::vector<Descriptor> all_descriptors() {
  return {Descriptor::nl, Descriptor::igc,   Descriptor::nl_igc,
          Descriptor::cf, Descriptor::nl_cf, Descriptor::igc_cf};
}

const Eigen::VectorXd& descriptor_histogram(const ShapeSignature& s, Descriptor d) {
  switch (d) {
    case Descriptor::nl:
      return s.harmonic.nl;
    case Descriptor::igc:
      return s.harmonic.igc;
    case Descriptor::cf:
      return s.cf;
    case Descriptor::nl_cf:
      return s.conformal.nl;
    case Descriptor::igc_cf:
      return s.conformal.igc;
    case Descriptor::nl_igc:
      break;
  }
  throw InvalidInput(std::string("descriptor ") + to_string(d) + " is a combination, not one histogram");
}

Eigen::MatrixXd signature_distances(const std::vector<ShapeSignature>& s, Descriptor d,
                                    HistogramDistance distance) {
  if (d == Descriptor::nl_igc)
    return over_mean(pairwise(s, Descriptor::nl, distance)) +
           over_mean(pairwise(s, Descriptor::igc, distance));
  return pairwise(s, d, distance);
}

}  // namespace hskel
