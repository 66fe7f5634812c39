// Minimum-cost assignment (Hungarian / Kuhn-Munkres, O(n^2 m)), used to match extremities between poses and
// joints to ground truth. Written by hand: none of the project's dependencies (Eigen, Ceres, CGAL, ...)
// exposes a linear assignment solver.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hskel {

// cost: rows x cols with rows <= cols (transpose otherwise). Returns for each row the column it is assigned
// to (distinct columns), minimising the total cost. Infinite entries mean "not allowed"; a row that can only
// be assigned to such entries gets -1. Throws InvalidInput for rows > cols or NaN entries.
std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost);

}  // namespace hskel
