#include "hskel/signature/shape_signature.h"

#include <chrono>
#include <cmath>
#include <optional>

#include "hskel/core/error.h"
#include "hskel/geometry/heat_smooth.h"
#include "hskel/signature/value_histogram.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Step 4 and the histograms of step 5, into s.
void histograms(ShapeSignature& s, const Mesh& mesh, const PoseGeometry& g, const Eigen::VectorXd& f,
                const Eigen::VectorXd& phi, const ShapeSignatureOptions& options) {
  Eigen::VectorXd K = g.ops.gaussian_curvature;
  if (options.curvature_smoothing > 0.0) {
    const double t = std::pow(options.curvature_smoothing * std::sqrt(g.area), 2);
    K = heat_smooth(g.ops.L, g.ops.vertex_area, K, t, &g.ops.elimination_order);
  }
  s.harmonic = isocurve_histograms(mesh, f, K, options.isocurves);
  s.cf_range = options.cf_range;
  s.cf = value_histogram(mesh, phi, -options.cf_range, options.cf_range, options.cf_bins);
  if (s.cf_max - s.cf_min > 1e-9) {
    s.conformal = isocurve_histograms(mesh, phi, K, options.isocurves);
    return;
  }
  // A constant phi has no levels: its NL and IGC are empty levels.
  const int n = options.isocurves.levels;
  s.conformal.isovalues = Eigen::VectorXd::LinSpaced(n, 0.5 / n, 1.0 - 0.5 / n);
  s.conformal.nl = s.conformal.igc = Eigen::VectorXd::Zero(n);
  s.conformal.curves.assign(n, 0);
  s.conformal.area = g.area;
  s.conformal.length_scale = s.harmonic.length_scale;
}

}  // namespace

bool ShapeSignatureOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  std::string sub;
  if (!field.is_valid(&sub)) return fail("field: " + sub);
  if (!isocurves.is_valid(&sub)) return fail("isocurves: " + sub);
  if (!(curvature_smoothing >= 0.0 && curvature_smoothing < 1.0))
    return fail("curvature_smoothing must be in [0, 1)");
  if (cf_bins < 2 || cf_bins > 100000) return fail("cf_bins must be in [2, 100000]");
  if (!(cf_range > 0.0 && std::isfinite(cf_range))) return fail("cf_range must be > 0");
  return true;
}

ShapeSignature shape_signature(const Mesh& input, const ShapeSignatureOptions& options,
                               const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("shape signature options: " + why);
  const auto start = Clock::now();
  ShapeSignature s;
  s.vertices = input.num_vertices();
  s.faces = input.num_faces();
  s.constraints = options.field.constraints;
  s.dropped_components = std::max(0, input.num_components() - 1);
  std::vector<int> to_input;
  std::optional<Mesh> largest;
  if (s.dropped_components > 0) largest = extract_component(input, 0, &to_input);
  const Mesh& mesh = largest ? *largest : input;
  if (s.dropped_components > 0)
    reporter.warn("the mesh has " + std::to_string(input.num_components()) +
                  " connected components; the signature describes the largest (" +
                  std::to_string(mesh.num_faces()) + " of " + std::to_string(input.num_faces()) + " faces)");
  auto original = [&](int v) { return to_input.empty() ? v : to_input[v]; };

  auto t0 = Clock::now();
  const PoseGeometry g = pose_geometry(mesh, options.field.harmonic.geodesic);
  s.area = g.area;
  s.seconds_geometry = seconds_since(t0);
  reporter.progress("signature", 0.25);

  t0 = Clock::now();
  const SignatureField field = signature_field(g, options.field, reporter);
  s.seconds_field = seconds_since(t0);
  s.source = original(field.source);
  s.source_reason = field.reason;
  for (const Extremity& e : field.extremities) {
    s.extremities.push_back(original(e.vertex));
    s.extremity_values.push_back(e.value);
  }
  reporter.progress("signature", 0.5);

  t0 = Clock::now();
  // The heat method's Poisson step factored L with the same vertices fixed as the conformal factor needs.
  const Eigen::VectorXd phi = conformal_factor(mesh, g.ops, options.conformal, g.geodesic->poisson_solver());
  s.seconds_conformal = seconds_since(t0);
  s.cf_min = phi.minCoeff();
  s.cf_max = phi.maxCoeff();
  reporter.progress("signature", 0.75);

  t0 = Clock::now();
  histograms(s, mesh, g, field.f, phi, options);
  s.seconds_histograms = seconds_since(t0);
  s.seconds_total = seconds_since(start);
  reporter.progress("signature", 1.0);
  return s;
}

}  // namespace hskel
