// Symmetry groups from mirror twins (SPEC stage 2's symmetry rule, made stable under remeshing).
//
// The paper's rule gives one boundary value to every extremity whose geodesic distance to the source is
// within a tolerance of another's (find_extremities, HarmonicFieldOptions::symmetry_tolerance). That rule is
// a threshold on a quantity that remeshing moves: the cheburashka's ears differ in distance to its face by
// about the default tolerance, above it as given and below it remeshed. As given, one ear then shared the
// arms' value and the other had its own; remeshed, both ears shared one arm's value and the other arm had its
// own. The harmonic function, its Reeb graph (which branch an arm hangs off) and the joints followed: the
// shoulder joint and the chest's junction moved far between the two runs.
//
// Here a group is a pair of mirror twins or a single extremity. Twins are told by their geodesic-distance
// descriptors (distance_quantiles on the reference, pose_geometry.h), which tell twins from look-alikes (the
// cheburashka's ears are nearer each other, and its arms too, than an ear is to a foot), and must lie at
// nearly the same distance from the source. Extremities at a similar distance that are no twins (a horse's
// tail beside its hind hooves, a figure's hands beside its ears) keep values of their own (measured:
// docs/tuning-log.md).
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
