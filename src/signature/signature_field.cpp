#include "hskel/signature/signature_field.h"

#include <cmath>
#include <limits>
#include <memory>

#include "hskel/core/error.h"

namespace hskel {
namespace {

// The main component's vertex nearest its area-weighted centroid: a point of the surface, not of its
// numbering (the same start as map_source's farthest-point sampling).
int central_start(const PoseGeometry& g) {
  const Mesh& m = *g.mesh;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double weight = 0.0;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.vertex_component()[v] == g.component)
      centroid += g.ops.vertex_area[v] * m.V().row(v).transpose(), weight += g.ops.vertex_area[v];
  if (weight > 0.0) centroid /= weight;
  int start = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (m.vertex_component()[v] != g.component) continue;
    const double d = (m.V().row(v).transpose() - centroid).squaredNorm();
    if (d < best) best = d, start = v;
  }
  if (start < 0) throw InvalidInput("signature field: the mesh has no referenced vertex");
  return start;
}

// The vertex of the main component where `value` is largest (finite values only), or smallest when `lowest`.
int extreme_vertex(const PoseGeometry& g, const Eigen::VectorXd& value, bool lowest) {
  const Mesh& m = *g.mesh;
  int best = -1;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (m.vertex_component()[v] != g.component || !std::isfinite(value[v])) continue;
    if (best < 0 || (lowest ? value[v] < value[best] : value[v] > value[best])) best = v;
  }
  return best;
}

int centre_vertex(const PoseGeometry& g, int samples) {
  const int start = central_start(g);
  Eigen::VectorXd nearest = g.geodesic->distance({start});
  Eigen::VectorXd centricity = Eigen::VectorXd::Zero(g.mesh->num_vertices());
  for (int s = 0; s < samples; ++s) {
    const int far = extreme_vertex(g, nearest, false);
    const Eigen::VectorXd d = g.geodesic->distance({far});
    centricity += d;
    nearest = s == 0 ? d : Eigen::VectorXd(nearest.cwiseMin(d));  // the start only picks the first sample
  }
  return extreme_vertex(g, centricity, true);
}

// The pipeline's extremities from `source` (harmonic_field's steps 1-3) and the harmonic function.
SignatureField from_source(const PoseGeometry& g, int source, const SignatureFieldOptions& o,
                           std::string reason) {
  const Mesh& m = *g.mesh;
  SignatureField r;
  r.source = source;
  r.reason = std::move(reason);
  const Eigen::VectorXd p = poisson_field(m, g.ops, source, o.harmonic);
  const Eigen::VectorXd distance = g.geodesic->distance({source});
  r.extremities = find_extremities(m, g.ops, p, source, distance, o.harmonic);
  if (r.extremities.empty())
    throw InvalidInput("signature field: the Poisson field from vertex " + std::to_string(source) +
                       " has no maximum of persistence " + std::to_string(o.harmonic.min_persistence) +
                       " (lower the harmonic field's min_persistence)");
  r.f = harmonic_function(m, g.ops.L, source, r.extremities, o.harmonic, &g.ops.elimination_order);
  return r;
}

SignatureField diameter_field(const PoseGeometry& g, const SignatureFieldOptions& o) {
  // Double sweeps: a = the farthest point from the start, b = the farthest from a, repeated from b until the
  // farthest point from b is a again.
  int a = extreme_vertex(g, g.geodesic->distance({central_start(g)}), false);
  Eigen::VectorXd da = g.geodesic->distance({a});
  int b = extreme_vertex(g, da, false);
  for (int s = 1; s < o.diameter_sweeps; ++s) {
    Eigen::VectorXd db = g.geodesic->distance({b});
    const int c = extreme_vertex(g, db, false);
    if (c == a) break;
    a = b, da = std::move(db), b = c;
  }
  if (a < 0 || b < 0 || a == b)
    throw InvalidInput("signature field: the surface has no diameter (a single point?)");
  // The source is the end of higher mean distance to the surface (the more remote one), so that which end
  // gets 0 and which 1 is a property of the surface, not of the sweeps' order.
  const Eigen::VectorXd db = g.geodesic->distance({b});
  double mean_a = 0.0, mean_b = 0.0;
  for (int v = 0; v < g.mesh->num_vertices(); ++v)
    if (g.mesh->vertex_component()[v] == g.component && std::isfinite(da[v]) && std::isfinite(db[v]))
      mean_a += g.ops.vertex_area[v] * da[v], mean_b += g.ops.vertex_area[v] * db[v];
  const double length = da[b];
  if (mean_b > mean_a) std::swap(a, b);
  SignatureField r;
  r.source = a;
  Extremity sink;
  sink.vertex = b;
  sink.value = 1.0;
  sink.persistence = 1.0;
  sink.symmetry_group = 0;
  sink.geodesic = length;
  r.extremities.push_back(sink);
  r.reason = "the ends of the geodesic diameter, vertices " + std::to_string(a) + " and " + std::to_string(b);
  r.f = harmonic_function(*g.mesh, g.ops.L, a, r.extremities, o.harmonic, &g.ops.elimination_order);
  return r;
}

}  // namespace

const char* to_string(FieldConstraints c) {
  switch (c) {
    case FieldConstraints::pipeline:
      return "pipeline";
    case FieldConstraints::centre:
      return "centre";
    case FieldConstraints::diameter:
      return "diameter";
  }
  return "?";
}

FieldConstraints field_constraints_from_string(const std::string& name) {
  for (FieldConstraints c :
       {FieldConstraints::pipeline, FieldConstraints::centre, FieldConstraints::diameter})
    if (name == to_string(c)) return c;
  throw InvalidInput("unknown field constraints '" + name + "' (known: pipeline, centre, diameter)");
}

bool SignatureFieldOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (centre_samples < 1) return fail("centre_samples must be >= 1");
  if (diameter_sweeps < 1) return fail("diameter_sweeps must be >= 1");
  std::string sub;
  if (!harmonic.is_valid(&sub)) return fail("harmonic: " + sub);
  if (!map.is_valid(&sub)) return fail("map: " + sub);
  return true;
}

SignatureField signature_field(const PoseGeometry& g, const SignatureFieldOptions& o,
                               const Reporter& reporter) {
  std::string why;
  if (!o.is_valid(&why)) throw InvalidInput("signature field options: " + why);
  if (g.mesh == nullptr || !g.geodesic) throw InvalidInput("signature field: the pose geometry is empty");
  SignatureField r;
  switch (o.constraints) {
    case FieldConstraints::pipeline: {
      const AutoSource s = choose_source(g, o.map);
      r = from_source(g, s.vertex, o, s.reason);
      break;
    }
    case FieldConstraints::centre: {
      const int c = centre_vertex(g, o.centre_samples);
      r = from_source(g, c, o,
                      "vertex " + std::to_string(c) + ", the least mean geodesic distance to " +
                          std::to_string(o.centre_samples) + " farthest-point samples");
      break;
    }
    case FieldConstraints::diameter:
      r = diameter_field(g, o);
      break;
  }
  reporter.debug("signature field (" + std::string(to_string(o.constraints)) + "): source " + r.reason +
                 "; " + std::to_string(r.extremities.size()) + " extremities");
  return r;
}

}  // namespace hskel
