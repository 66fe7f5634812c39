// The two isocurve histograms of paper §4.4 (SPEC "Shape signature"), eqs. (7) and (8): for a scalar field
// phi normalised to [0, 1] and n isovalues phi_i, with C_i the isocurves of phi = phi_i (level_sets.h),
//   NL(phi_i)  = (1 / s) sum_{c in C_i} length(c)                     normalised length
//   IGC(phi_i) = A sum_{c in C_i} (int_c K dl) / (int_c dl)            integrated Gaussian curvature
// Isovalues: the midpoints phi_i = (i - 1/2) / n, i = 1..n (the paper's i / n puts the last level on the
// maximum itself, where the level set is a point). Length scale s: the paper divides by the bounding-box
// diagonal d. d is not pose-invariant (a horse that lifts a leg, a figure that spreads its arms changes its
// box while its surface stays the same), so the default is the intrinsic sqrt(A), A the surface area,
// unchanged by bending; LengthScale::bbox_diagonal gives the paper's d (the measured spread of both over the
// poses of a character: docs/tuning-log.md). IGC: each curve's mean Gaussian curvature is a curvature (1 /
// length^2); the paper leaves the scale open, and the factor A makes IGC dimensionless, so that a scaled copy
// of a shape has the same IGC.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/mesh/mesh.h"

namespace hskel {

enum class LengthScale { sqrt_area, bbox_diagonal };
// "sqrt-area", "bbox-diagonal"
const char* to_string(LengthScale s);
// The inverse of to_string; throws InvalidInput naming the known values.
LengthScale length_scale_from_string(const std::string& name);

struct IsocurveHistogramOptions {
  int levels = 64;                                    // n [paper §4.4: n uniform isovalues]
  LengthScale length_scale = LengthScale::sqrt_area;  // s of NL [hskel; the paper: the bbox diagonal]
  bool is_valid(std::string* why) const;
};

struct IsocurveHistograms {
  Eigen::VectorXd isovalues;  // n values phi_i in (0, 1)
  Eigen::VectorXd nl;         // n NL(phi_i)
  Eigen::VectorXd igc;        // n IGC(phi_i)
  std::vector<int> curves;    // n, the number of isocurves of each level
  double length_scale = 0.0;  // s
  double area = 0.0;          // A: the area of the faces where phi is defined
};

// The histograms of `field`.
//   mesh   the surface
//   field  #V scalar field (NaN = outside its domain: faces with a NaN corner are left out); normalised here
//   to
//          [0, 1] by its finite minimum and maximum
//   K      #V Gaussian curvature per vertex (MeshOperators::gaussian_curvature, or a smoothed copy)
// Throws InvalidInput for invalid options, sizes that do not match the mesh, or a field that is constant (or
// has no finite value) on its domain: it has no levels to compare.
IsocurveHistograms isocurve_histograms(const Mesh& mesh, const Eigen::VectorXd& field,
                                       const Eigen::VectorXd& K,
                                       const IsocurveHistogramOptions& options = {});

}  // namespace hskel
