// A joint at the centre of its score's plateau, not at its highest point (ExtractOptions::plateau_fraction,
// SPEC stage 6, between the score's maxima and the placement at kinks).
//
// Why: along a neck or a spine that bends evenly over a long stretch, the score is a broad bump, and its
// highest point moves with the triangulation's noise: along a Fox's head-to-neck branch the score's plateau
// is the same as given and remeshed, but it peaks at different ends of it, and the neck joint moved with the
// peak (docs/tuning-log.md). The middle of the bump does not hinge on which of its points is a few hundredths
// higher.
#pragma once

#include <vector>

namespace hskel {

// Each of `maxima` (increasing indices into `score`) moved to the centre of its plateau: the contiguous run of
// `allowed` indices around it where the score is at least (1 - fraction) times its own, within half the way to
// each neighbouring maximum. The centre is the mean of the run's arc lengths `arc`; the maximum moves to the
// run's index whose arc length is nearest it (the maximum itself on a tie). fraction 0 leaves every maximum where
// it is. The result is increasing. Throws InvalidInput when the sizes do not match, the fraction is not in [0, 1),
// or the maxima are not increasing allowed indices.
std::vector<int> plateau_centres(const std::vector<int>& maxima, const std::vector<double>& score,
                                 const std::vector<double>& arc, const std::vector<bool>& allowed,
                                 double fraction);

}  // namespace hskel
