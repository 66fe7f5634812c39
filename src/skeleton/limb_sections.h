// Cross-sections of a limb: level sets of the geodesic distance from its extremity (an extension of the
// paper's §3.4 isocurves for the leaf branches of the skeleton).
//
// Why: the isocurves of the harmonic function f cut a limb square to its axis only away from the body. A limb
// that leaves the body at a steep angle to the direction f increases along (an arm leaving a torso sideways,
// a thigh against a belly) shares its first part with the body's isocurves: the leaf branch of the Reeb graph
// starts at the split saddle, whose isocurve runs from the armpit to the top of the limb, often near the
// first joint. That part of the limb has no cross-section, so its joints (an elbow, a shoulder) cannot be
// found there. The level sets of the geodesic distance d from the limb's tip are loops around the limb all
// the way up to where it meets the body; d is isometry-invariant, so the section at a given d is the same
// material loop in every pose, whatever the triangulation. On the synthetic figure's arm the sections stay
// circles of the arm's radius from the tip's cap to the body, past the elbow's bulge, while the f-branch of
// the same arm starts close to the elbow (docs/tuning-log.md).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/mesh/mesh.h"
#include "hskel/reeb/level_sets.h"

namespace hskel {

// The sections at distances j * step, j = 1 .. count, from the tip:
//   mesh          the pose
//   tip_distance  #V geodesic distance from the limb's extremity (NaN off its component)
//   H, K          #V mean and Gaussian curvature, integrated along the sections
// result[j - 1] is the component of the level set d = j * step nearest the previous section's centre (the
// tip vertex for the first): the loop around the limb. A level with no curve (beyond the far end of the
// surface) gives an Isocurve of length 0; so do all the levels after it.
// Throws InvalidInput when step <= 0, count < 0 or a field has the wrong size.
std::vector<Isocurve> limb_sections(const Mesh& mesh, const Eigen::VectorXd& tip_distance, double step, int count,
                                    const Eigen::VectorXd& H = {}, const Eigen::VectorXd& K = {});

// The index of the cap's rim among sections from limb_sections(): the first section j (at distance
// (j + 1) * step) with (j + 1) * step >= pi/2 * its radius (= length / 4). On a hemispherical cap of radius r
// that is the rim, at pi/2 r from the pole, whose centre is the centre of the tip's sphere: where the bone ends.
// When no section gets there but one comes within 10% (a cap flatter than a hemisphere: a lion's head seen from
// its nose), the one nearest; sections.size() when there is none.
int cap_section(const std::vector<Isocurve>& sections, double step);

// Where each pose's limb sections end, at the body: lengths[k] are the lengths of pose k's sections of one
// limb (from limb_sections(); they end at the first of length 0), start[k] the first section past the limb's
// split saddle in pose k. From start[k] on, the sections are the limb's while their radius (length / 2 pi,
// the mean over +-2 sections) stays within (1 + growth) of the limb's radius at the saddle: the median over
// the poses of their radius at section start[k] - 1, the same material loop in every pose. result[k] is the
// number of pose k's sections that are the limb's (at least min(start[k], its non-empty sections)). A single
// pose's radius at the saddle would let that pose's own noise end the limb: on two remeshed cheburashka poses
// whose hand tip lay on another finger, the sections from that tip were narrower at the saddle and ended well
// before the other poses'. Throws InvalidInput when the sizes differ or growth < 0.
std::vector<int> limb_section_ends(const std::vector<std::vector<double>>& lengths, const std::vector<int>& start,
                                   double growth);

// A per-vertex field interpolated at a curve's points (linearly along their edges): the mean and the largest
// value over the points (0 for a curve without points).
struct CurveFieldStats {
  double mean = 0.0;
  double max = 0.0;
};
CurveFieldStats field_on_curve(const Mesh& mesh, const Eigen::VectorXd& field, const Isocurve& curve);

}  // namespace hskel
