#include "hskel/signature/isocurve_histograms.h"

#include <cmath>
#include <limits>

#include "hskel/core/error.h"
#include "hskel/geometry/mass_matrix.h"
#include "hskel/reeb/level_sets.h"

namespace hskel {

const char* to_string(LengthScale s) { return s == LengthScale::sqrt_area ? "sqrt-area" : "bbox-diagonal"; }

LengthScale length_scale_from_string(const std::string& name) {
  if (name == "sqrt-area") return LengthScale::sqrt_area;
  if (name == "bbox-diagonal") return LengthScale::bbox_diagonal;
  throw InvalidInput("unknown length scale '" + name + "' (known: sqrt-area, bbox-diagonal)");
}

bool IsocurveHistogramOptions::is_valid(std::string* why) const {
  if (levels >= 2 && levels <= 100000) return true;
  if (why) *why = "levels must be in [2, 100000]";
  return false;
}

IsocurveHistograms isocurve_histograms(const Mesh& mesh, const Eigen::VectorXd& field,
                                       const Eigen::VectorXd& K, const IsocurveHistogramOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("isocurve histogram options: " + why);
  const int nv = mesh.num_vertices();
  if (field.size() != nv || K.size() != nv)
    throw InvalidInput("isocurve_histograms: the field and K need one value per vertex (" +
                       std::to_string(nv) + ")");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int v = 0; v < nv; ++v)
    if (std::isfinite(field[v])) lo = std::min(lo, field[v]), hi = std::max(hi, field[v]);
  if (!(hi > lo) || !(hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi))))
    throw InvalidInput(
        "isocurve_histograms: the field is constant (or undefined) on the surface, it has no levels");
  Eigen::VectorXd phi(nv);
  for (int v = 0; v < nv; ++v)
    phi[v] = std::isfinite(field[v]) ? (field[v] - lo) / (hi - lo) : std::numeric_limits<double>::quiet_NaN();

  IsocurveHistograms h;
  const Eigen::VectorXd face_area = face_areas(mesh);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& F = mesh.F();
    if (std::isfinite(phi[F(f, 0)]) && std::isfinite(phi[F(f, 1)]) && std::isfinite(phi[F(f, 2)]))
      h.area += face_area[f];
  }
  if (!(h.area > 0.0)) throw InvalidInput("isocurve_histograms: the field's domain has no area");
  h.length_scale = options.length_scale == LengthScale::sqrt_area ? std::sqrt(h.area) : mesh.bbox_diagonal();

  const int n = options.levels;
  std::vector<double> values(n);
  for (int i = 0; i < n; ++i) values[i] = (i + 0.5) / n;
  const auto sets = level_sets(mesh, phi, values, {}, K);
  h.isovalues = Eigen::Map<const Eigen::VectorXd>(values.data(), n);
  h.nl = Eigen::VectorXd::Zero(n);
  h.igc = Eigen::VectorXd::Zero(n);
  h.curves.assign(n, 0);
  // A curve shorter than this carries no mean curvature worth the name (a level grazing a vertex).
  const double shortest = 1e-9 * h.length_scale;
  for (int i = 0; i < n; ++i)
    for (const Isocurve& c : sets[i]) {
      ++h.curves[i];
      h.nl[i] += c.length / h.length_scale;
      if (c.length > shortest) h.igc[i] += h.area * c.integral_K / c.length;
    }
  return h;
}

}  // namespace hskel
