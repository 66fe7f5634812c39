// Symmetry groups from mirror twins (SPEC stage 2's symmetry rule, made stable under remeshing).
//
// The paper's rule gives one boundary value to every extremity whose geodesic distance to the source is within
// a tolerance of another's (find_extremities, HarmonicFieldOptions::symmetry_tolerance). That rule is a threshold
// on a quantity that remeshing moves: the cheburashka's ears lie 5.4% apart in distance to its face as given and
// 4.7% on the benchmark's seed-8 remeshing, on either side of the 5% default. As given, one ear then shared the
// arms' value and the other had its own; remeshed, both ears shared one arm's value and the other arm had its own.
// The harmonic function, its Reeb graph (which branch an arm hangs off) and the joints followed: the shoulder
// joint and the chest's junction were 0.087 and 0.061 of the diagonal apart between the two runs.
//
// Here a group is a pair of mirror twins or a single extremity. Twins are told by their geodesic-distance
// descriptors (distance_quantiles on the reference, pose_geometry.h), which tell twins from look-alikes (the
// cheburashka's ears 0.029 apart and its arms 0.017, relative; an ear and a foot 0.065-0.086), and must lie at
// nearly the same distance from the source. Extremities at a similar distance that are no twins (a horse's tail
// beside its hind hooves, a figure's hands beside its ears) keep values of their own. Measured on the benchmark
// (ten shared sets, seeds 1-10, docs/benchmarks.md): triangulation invariance 0.0064 -> 0.0061 of the diagonal,
// runs over 1% 7 -> 4 of 100; the cheburashka 0.0091 -> 0.0073 (seeds 6 and 8: 0.0140 / 0.0157 -> 0.0076 /
// 0.0085).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <utility>
#include <vector>

#include "hskel/harmonic/harmonic_field.h"

namespace hskel {

// Mirror twins among `members` (indices into `descriptors`), nearest first: the two whose descriptors are nearest
// (relative difference (a - b).norm() / b.norm(), a before b in `members`), if under `tolerance` and
// `admissible(a, b)` (when set), then the next two among the rest, and so on.
std::vector<std::pair<int, int>> nearest_descriptor_pairs(const std::vector<int>& members,
                                                          const std::vector<Eigen::VectorXd>& descriptors,
                                                          double tolerance,
                                                          const std::function<bool(int, int)>& admissible = {});

// Regroups `extremities` (their symmetry_group and value): the two extremities with the nearest descriptors
// (relative difference (a - b).norm() / b.norm()) form a group when that difference is under mirror_tolerance and
// their geodesic distances to the source differ by at most distance_tolerance times the smaller; then the next
// two among the rest, and so on. Every other extremity is a group of its own. Groups are numbered by increasing
// distance to the source; values are recomputed (assign_boundary_values). Returns the number of pairs. Throws
// InvalidInput when there is not one descriptor per extremity or a tolerance is negative or not finite, and
// SolverFailure as assign_boundary_values does.
int group_mirror_twins(std::vector<Extremity>& extremities, const std::vector<Eigen::VectorXd>& descriptors,
                       double mirror_tolerance, double distance_tolerance);

}  // namespace hskel
