// Distance matrices of signatures: symmetric with a zero diagonal, the combination NL+IGC as the sum of the
// two matrices over their means, names.
#include "hskel/signature/signature_distances.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"

namespace hskel {
namespace {

ShapeSignature fake(double nl, double igc, double cf) {
  ShapeSignature s;
  s.harmonic.nl = Eigen::VectorXd::Constant(3, nl);
  s.harmonic.igc = Eigen::VectorXd::Constant(3, igc);
  s.conformal.nl = s.harmonic.nl;
  s.conformal.igc = s.harmonic.igc;
  s.cf = Eigen::VectorXd::Constant(2, cf);
  return s;
}

TEST(SignatureDistances, MatricesAndTheCombination) {
  const std::vector<ShapeSignature> s{fake(0, 0, 0), fake(1, 10, 0.5), fake(3, 10, 1)};
  const Eigen::MatrixXd nl = signature_distances(s, Descriptor::nl, HistogramDistance::l1);
  EXPECT_DOUBLE_EQ(nl(0, 1), 3.0);
  EXPECT_DOUBLE_EQ(nl(1, 2), 6.0);
  EXPECT_DOUBLE_EQ(nl(2, 0), 9.0);
  EXPECT_TRUE(nl.isApprox(nl.transpose()));
  EXPECT_DOUBLE_EQ(nl.diagonal().cwiseAbs().sum(), 0.0);
  const Eigen::MatrixXd igc = signature_distances(s, Descriptor::igc, HistogramDistance::l1);
  const Eigen::MatrixXd both = signature_distances(s, Descriptor::nl_igc, HistogramDistance::l1);
  // Means of the distinct pairs: NL (3 + 6 + 9) / 3 = 6, IGC (30 + 0 + 30) / 3 = 20.
  EXPECT_DOUBLE_EQ(both(0, 1), 3.0 / 6.0 + 30.0 / 20.0);
  EXPECT_DOUBLE_EQ(both(1, 2), 6.0 / 6.0 + igc(1, 2) / 20.0);
  EXPECT_THROW(descriptor_histogram(s[0], Descriptor::nl_igc), InvalidInput);
  for (Descriptor d : all_descriptors()) EXPECT_EQ(descriptor_from_string(to_string(d)), d);
  EXPECT_EQ(descriptor_from_string("nl+igc"), Descriptor::nl_igc);
  EXPECT_THROW(descriptor_from_string("HKS"), InvalidInput);
}

TEST(SignatureDistances, DifferentLevelsThrow) {
  std::vector<ShapeSignature> s{fake(0, 0, 0), fake(1, 1, 1)};
  s[1].harmonic.nl = Eigen::VectorXd::Zero(4);
  EXPECT_THROW(signature_distances(s, Descriptor::nl, HistogramDistance::l2), InvalidInput);
}

}  // namespace
}  // namespace hskel
