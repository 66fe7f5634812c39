#include "hskel/skeleton/match_extremities.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "hskel/core/assignment.h"
#include "hskel/core/error.h"
#include "hskel/geometry/gradient.h"
#include "hskel/geometry/vertex_normals.h"

namespace hskel {

double mirror_orientation(const PoseGeometry& g, const Eigen::VectorXd& ds, const Eigen::VectorXd& da,
                          const Eigen::VectorXd& db, double radius) {
  const Mesh& m = *g.mesh;
  const Eigen::MatrixX3d Ga = face_gradient(m, da.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; }));
  const Eigen::MatrixX3d Gb = face_gradient(m, db.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; }));
  const Eigen::MatrixX3d N = face_normals(m);
  double s = 0.0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const double d = (ds[m.F()(f, 0)] + ds[m.F()(f, 1)] + ds[m.F()(f, 2)]) / 3.0;
    if (!(d < radius)) continue;
    const Eigen::Vector3d ga = Ga.row(f), gb = Gb.row(f);
    double area = 0.0;
    for (int k = 0; k < 3; ++k) area += g.ops.vertex_area[m.F()(f, k)];  // weights only; any positive measure
    s += area * N.row(f).dot(ga.cross(gb));
  }
  return s;
}

ReferenceExtremities reference_extremities(const PoseGeometry& ref, int ref_source,
                                           const std::vector<Extremity>& extremities, int quantiles) {
  ReferenceExtremities r;
  r.geometry = &ref;
  r.extremities = extremities;
  for (const auto& e : extremities) {
    r.distance.push_back(ref.geodesic->distance({e.vertex}));
    r.descriptor.push_back(distance_quantiles(ref, r.distance.back(), quantiles));
  }
  r.from_source = ref.geodesic->distance({ref_source});
  return r;
}

ExtremityMatch match_extremities(const ReferenceExtremities& reference, const PoseGeometry& pose, int pose_source,
                                 const HarmonicFieldOptions& options, double max_mismatch,
                                 const std::string& pose_name, int quantiles) {
  const PoseGeometry& ref = *reference.geometry;
  const std::vector<Extremity>& ref_ext = reference.extremities;
  const std::vector<Eigen::VectorXd>& ref_d = reference.distance;
  const std::vector<Eigen::VectorXd>& ref_q = reference.descriptor;
  // Candidates are detected with a lower persistence than the reference's extremities, lowered further (down to
  // a tenth) while the pose has fewer than the reference: how prominent a short limb's Poisson maximum is
  // depends on the pose and the triangulation (measured: a remeshed cat pose and a coarse Fox frame lost one
  // extremity at half the reference's threshold). The assignment below takes the best of the candidates.
  HarmonicFieldOptions o = options;
  const Eigen::VectorXd p = poisson_field(*pose.mesh, pose.ops, pose_source, o);
  const Eigen::VectorXd from_source = pose.geodesic->distance({pose_source});
  std::vector<Extremity> cand;
  for (const double factor : {0.5, 0.25, 0.1}) {
    o.min_persistence = options.min_persistence * factor;
    cand = find_extremities(*pose.mesh, pose.ops, p, pose_source, from_source, o);
    if (cand.size() >= ref_ext.size()) break;
  }
  const int nr = static_cast<int>(ref_ext.size()), nc = static_cast<int>(cand.size());
  if (nc < nr) {
    std::ostringstream msg;
    msg << pose_name << ": found " << nc << " extremities but the reference has " << nr
        << "; the poses cannot be given the same boundary constraints (is it the same character? a limb "
           "touching the body merges two extremities)";
    throw InvalidInput(msg.str());
  }
  const double sr = std::sqrt(ref.area), sp = std::sqrt(pose.area);
  std::vector<Eigen::VectorXd> pose_d(nc), pose_q(nc);
  for (int j = 0; j < nc; ++j) {
    pose_d[j] = pose.geodesic->distance({cand[j].vertex});
    pose_q[j] = distance_quantiles(pose, pose_d[j], quantiles);
  }
  Eigen::MatrixXd cost(nr, nc);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nc; ++j) {
      const double gi = ref_ext[i].geodesic / sr, gj = cand[j].geodesic / sp;
      cost(i, j) = std::abs(gj - gi) / std::max(gi, 1e-12) + (pose_q[j] - ref_q[i]).norm() / ref_q[i].norm();
    }
  const std::vector<int> a = min_cost_assignment(cost);
  ExtremityMatch out;
  out.vertices.resize(nr);
  std::vector<int> col(nr);
  for (int i = 0; i < nr; ++i) {
    col[i] = a[i];
    out.max_mismatch = std::max(out.max_mismatch, cost(i, a[i]));
    if (cost(i, a[i]) > max_mismatch) {
      std::ostringstream msg;
      msg << pose_name << ": extremity " << i << " of the reference (vertex " << ref_ext[i].vertex
          << ") has no counterpart: best relative mismatch " << cost(i, a[i]) << " > " << max_mismatch
          << " (are the poses of one character, and near-isometric?)";
      throw InvalidInput(msg.str());
    }
  }
  // Mirror pairs: symmetry groups of exactly two extremities.
  std::map<int, std::vector<int>> groups;
  for (int i = 0; i < nr; ++i) groups[ref_ext[i].symmetry_group].push_back(i);
  const Eigen::VectorXd& ref_s = reference.from_source;
  const Eigen::VectorXd pose_s = pose.geodesic->distance({pose_source});
  for (const auto& [g, members] : groups) {
    if (members.size() != 2) continue;
    const int i = members[0], j = members[1];
    const double r0 = 0.5 * std::min(ref_ext[i].geodesic, ref_ext[j].geodesic);
    const double rk = 0.5 * std::min(cand[col[i]].geodesic, cand[col[j]].geodesic);
    const double o0 = mirror_orientation(ref, ref_s, ref_d[i], ref_d[j], r0);
    const double ok = mirror_orientation(pose, pose_s, pose_d[col[i]], pose_d[col[j]], rk);
    if (o0 * ok < 0.0) {
      std::swap(col[i], col[j]);
      ++out.mirror_swaps;
    }
  }
  for (int i = 0; i < nr; ++i) out.vertices[i] = cand[col[i]].vertex;
  return out;
}

}  // namespace hskel
