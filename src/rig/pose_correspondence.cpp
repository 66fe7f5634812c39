#include "hskel/rig/pose_correspondence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/geometry/vertex_normals.h"

namespace hskel {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The weighted squared residual of the pose's values `p` against the reference's `d` with scales `s` (L each).
double energy(const double* p, const double* d, const double* s, int L) {
  double e = 0.0;
  for (int l = 0; l < L; ++l) {
    const double r = (p[l] - d[l]) * s[l];
    e += r * r;
  }
  return e;
}

struct InFace {
  double energy = std::numeric_limits<double>::infinity();
  int face = -1;
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
};

// Least squares over a triangle's barycentric coordinates of the linearly interpolated values; the constrained
// optimum is interior, on an edge, or at a corner, and all seven are tried.
InFace best_in_face(const Mesh& m, const RowMatrix& P, int f, const Eigen::RowVectorXd& d,
                    const Eigen::RowVectorXd& s) {
  const int a = m.F()(f, 0), b = m.F()(f, 1), c = m.F()(f, 2);
  const Eigen::RowVectorXd pa = P.row(a), eb = P.row(b) - pa, ec = P.row(c) - pa;
  const Eigen::RowVectorXd r0 = (pa - d).cwiseProduct(s), gb = eb.cwiseProduct(s), gc = ec.cwiseProduct(s);
  InFace best;
  auto consider = [&](double u, double w) {  // u: weight of b, w: weight of c
    if (!(u >= -1e-12 && w >= -1e-12 && u + w <= 1.0 + 1e-12)) return;
    u = std::max(u, 0.0), w = std::max(w, 0.0);
    const double e = (r0 + u * gb + w * gc).squaredNorm();
    if (e < best.energy) best = {e, f, Eigen::Vector3d(1.0 - u - w, u, w)};
  };
  // Interior: the 2-by-2 normal equations.
  const double bb = gb.dot(gb), cc = gc.dot(gc), bc = gb.dot(gc), rb = r0.dot(gb), rc = r0.dot(gc);
  const double det = bb * cc - bc * bc;
  if (det > 1e-300) consider((-rb * cc + rc * bc) / det, (-rc * bb + rb * bc) / det);
  // Edges ab (w = 0), ac (u = 0), bc (u + w = 1) and the corners.
  if (bb > 0.0) consider(std::clamp(-rb / bb, 0.0, 1.0), 0.0);
  if (cc > 0.0) consider(0.0, std::clamp(-rc / cc, 0.0, 1.0));
  const Eigen::RowVectorXd g = gc - gb;
  const double gg = g.dot(g);
  if (gg > 0.0) {
    const double t = std::clamp(-(r0 + gb).dot(g) / gg, 0.0, 1.0);
    consider(1.0 - t, t);
  }
  consider(0.0, 0.0), consider(1.0, 0.0), consider(0.0, 1.0);
  return best;
}

}  // namespace

SurfacePoints identity_correspondence(const Mesh& m) {
  SurfacePoints out;
  const int n = m.num_vertices();
  out.face.setConstant(n, -1);
  out.barycentric.setZero(n, 3);
  out.position = m.V();
  for (int v = 0; v < n; ++v) {
    if (m.vf_offset()[v] == m.vf_offset()[v + 1]) continue;
    const int f = m.vf_index()[m.vf_offset()[v]];
    out.face[v] = f;
    for (int c = 0; c < 3; ++c)
      if (m.F()(f, c) == v) out.barycentric(v, c) = 1.0;
  }
  return out;
}

SurfacePoints intrinsic_correspondence(const Mesh& ref, const Eigen::MatrixXd& Dc, const Eigen::MatrixXd& Sc,
                                       const Mesh& pose, const Eigen::MatrixXd& Pc) {
  if (Dc.rows() != ref.num_vertices() || Sc.rows() != Dc.rows() || Sc.cols() != Dc.cols() ||
      Pc.rows() != pose.num_vertices() || Pc.cols() != Dc.cols())
    throw InvalidInput("intrinsic_correspondence: the fields' sizes do not match the meshes");
  const RowMatrix D = Dc, S = Sc, P = Pc;  // rows contiguous: one vertex's fields together
  const int L = static_cast<int>(D.cols());
  const int n = ref.num_vertices(), np = pose.num_vertices();
  SurfacePoints out;
  out.face.setConstant(n, -1);
  out.barycentric.setZero(n, 3);
  out.position.setZero(n, 3);
  std::vector<int> at(n, -1);  // the pose vertex each reference vertex's search ended at
  auto global_best = [&](int v) {
    int best = 0;
    double e = std::numeric_limits<double>::infinity();
    for (int u = 0; u < np; ++u) {
      if (pose.vf_offset()[u] == pose.vf_offset()[u + 1]) continue;
      const double x = energy(P.row(u).data(), D.row(v).data(), S.row(v).data(), L);
      if (x < e) e = x, best = u;
    }
    return best;
  };
  auto descend = [&](int v, int u) {
    double e = energy(P.row(u).data(), D.row(v).data(), S.row(v).data(), L);
    for (bool moved = true; moved;) {
      moved = false;
      const int at_u = u;
      for (int i = pose.vv_offset()[at_u]; i < pose.vv_offset()[at_u + 1]; ++i) {
        const int w = pose.vv_index()[i];
        const double x = energy(P.row(w).data(), D.row(v).data(), S.row(v).data(), L);
            if (x < e) e = x, u = w, moved = true;
      }
    }
    return std::make_pair(u, e);
  };
  // Breadth-first over the reference, each vertex seeded by its processed neighbours' ends.
  std::vector<int> queue;
  std::vector<bool> queued(n, false);
  for (int start = 0; start < n; ++start) {
    if (queued[start]) continue;
    queued[start] = true;
    queue.assign(1, start);
    for (size_t q = 0; q < queue.size(); ++q) {
      const int v = queue[q];
      std::vector<int> seeds;
      for (int i = ref.vv_offset()[v]; i < ref.vv_offset()[v + 1]; ++i) {
        const int w = ref.vv_index()[i];
        if (at[w] >= 0 && std::find(seeds.begin(), seeds.end(), at[w]) == seeds.end()) seeds.push_back(at[w]);
        if (!queued[w]) queued[w] = true, queue.push_back(w);
      }
      if (seeds.empty()) seeds.push_back(global_best(v));
      std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
      for (int s : seeds) {
        const auto r = descend(v, s);
        if (r.second < best.second) best = r;
      }
      at[v] = best.first;
      InFace f;
      for (int i = pose.vf_offset()[best.first]; i < pose.vf_offset()[best.first + 1]; ++i) {
        const InFace g = best_in_face(pose, P, pose.vf_index()[i], D.row(v), S.row(v));
        if (g.energy < f.energy) f = g;
      }
      out.face[v] = f.face;
      out.barycentric.row(v) = f.bary.transpose();
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      if (f.face >= 0)
        for (int c = 0; c < 3; ++c) x += f.bary[c] * pose.V().row(pose.F()(f.face, c)).transpose();
      else
        x = pose.V().row(best.first).transpose();
      out.position.row(v) = x.transpose();
    }
  }
  return out;
}

int refine_by_closest_point(SurfacePoints& pts, const Mesh& pose, const ClosestPointQuery& query,
                            const Eigen::MatrixX3d& skinned, const Eigen::MatrixX3d& normals, double max_distance) {
  if (skinned.rows() != pts.position.rows() || normals.rows() != skinned.rows())
    throw InvalidInput("refine_by_closest_point: one skinned vertex and normal per point is needed");
  const Eigen::MatrixX3d N = face_normals(pose);
  int moved = 0;
  for (Eigen::Index v = 0; v < skinned.rows(); ++v) {
    const SurfacePoint s = query.closest(skinned.row(v).transpose());
    if (s.face < 0 || s.distance > max_distance || N.row(s.face).dot(normals.row(v)) <= 0.0) continue;
    pts.face[v] = s.face;
    pts.barycentric.row(v) = s.barycentric.transpose();
    pts.position.row(v) = s.position.transpose();
    ++moved;
  }
  return moved;
}

}  // namespace hskel
