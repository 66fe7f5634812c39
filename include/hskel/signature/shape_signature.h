// Pose-invariant shape signature (paper §4.4, SPEC "Shape signature"): the driver.
//   1. Domain       the largest connected component (loose parts, e.g. a wolf's eyes, are left out and
//   counted).
//   2. Operators    pose_geometry: the intrinsic Delaunay cotan Laplacian, mass, curvatures, heat geodesics.
//   3. Field f      the pipeline's harmonic function with automatic constraints (signature_field.h).
//   4. Histograms   NL and IGC of f at n isovalues (isocurve_histograms.h), K optionally heat-smoothed first.
//   5. Baseline     the conformal factor phi (conformal_factor.h) and its area-weighted histogram over the
//   fixed
//                   range [-cf_range, cf_range] (value_histogram.h): phi is already scale-free with zero
//                   mean, so a fixed range compares the shapes' values directly, as Ben-Chen & Gotsman do,
//                   and a constant phi (a sphere) is one full middle bin. NL and IGC of phi (normalised to
//                   [0, 1]), the paper's other use of phi, come with it.
// Every step is intrinsic, so the signature does not change under rigid motion, scaling or vertex
// relabelling, and changes under bending and remeshing only by the discretisation error (tests/signature).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"
#include "hskel/signature/conformal_factor.h"
#include "hskel/signature/isocurve_histograms.h"
#include "hskel/signature/signature_field.h"

namespace hskel {

struct ShapeSignatureOptions {
  SignatureFieldOptions field;         // the constraints of f
  IsocurveHistogramOptions isocurves;  // n and the length scale of NL (for f and for phi)
  // K is smoothed by one implicit heat step of time (curvature_smoothing x sqrt(A))^2 (heat_smooth.h) before
  // IGC integrates it along the isocurves [hskel]; 0 = the raw angle defect over the vertex area.
  double curvature_smoothing = 0.02;
  // Bins of the conformal-factor histogram [hskel]: odd, so that phi = 0, the mean, is a bin's centre and a
  // near-constant phi (a sphere) falls in one bin rather than on the edge between two.
  int cf_bins = 65;
  double cf_range = 4.0;  // the histogram covers [-cf_range, cf_range] [hskel]
  ConformalFactorOptions conformal;
  bool is_valid(std::string* why) const;
};

struct ShapeSignature {
  IsocurveHistograms harmonic;   // NL and IGC of f
  IsocurveHistograms conformal;  // NL and IGC of phi normalised to [0, 1]
  Eigen::VectorXd cf;            // cf_bins area fractions of phi (sum 1)
  double cf_range = 0.0;
  double cf_min = 0.0, cf_max = 0.0;  // phi's range on the surface
  // f's constraints (vertex indices of the mesh as given) and how they were chosen.
  int source = -1;
  std::vector<int> extremities;
  std::vector<double> extremity_values;
  std::string source_reason;
  FieldConstraints constraints = FieldConstraints::diameter;
  int vertices = 0, faces = 0;  // of the mesh as given
  int dropped_components = 0;   // components other than the largest, left out
  double area = 0.0;            // of the largest component
  // Seconds: operators and geodesic solver, f (constraints and solves), phi, the histograms, the whole call.
  double seconds_geometry = 0.0, seconds_field = 0.0, seconds_conformal = 0.0, seconds_histograms = 0.0,
         seconds_total = 0.0;
};

// The signature of one shape. Throws InvalidInput for invalid options or a shape the field cannot be built on
// (signature_field.h), SolverFailure when a solve fails.
ShapeSignature shape_signature(const Mesh& mesh, const ShapeSignatureOptions& options = {},
                               const Reporter& reporter = silent_reporter());

}  // namespace hskel
