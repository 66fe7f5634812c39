// Distances between two histograms of equal length (paper §4.4: shapes are compared by histogram distance).
//   l1           sum_k |a_k - b_k|
//   l2           sqrt(sum_k (a_k - b_k)^2)
//   chi_squared  1/2 sum_k (a_k - b_k)^2 / (|a_k| + |b_k|), bins where both are 0 left out
//   emd          the 1-D earth mover's distance: sum_k |A_k - B_k| / n, A and B the cumulative sums (bin
//   width 1/n,
//                the histograms' domain being [0, 1]); for two histograms of one total mass it is the work of
//                moving one onto the other, and for others (NL and IGC are not distributions) it is the L1
//                distance of the cumulative sums, a norm that charges the difference of mass too.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hskel {

enum class HistogramDistance { l1, l2, chi_squared, emd };
// "l1", "l2", "chi2", "emd"
const char* to_string(HistogramDistance d);
// The inverse of to_string; throws InvalidInput naming the known values.
HistogramDistance histogram_distance_from_string(const std::string& name);
// Every distance, in the order above.
std::vector<HistogramDistance> all_histogram_distances();

// Throws InvalidInput when the lengths differ or a value is not finite.
double histogram_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b, HistogramDistance distance);

}  // namespace hskel
