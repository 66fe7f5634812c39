#include "hskel/geometry/intrinsic_delaunay.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {

namespace {

// Area of a triangle from its side lengths (Heron, in the form stable for slivers: Kahan's ordering).
double heron_area(double a, double b, double c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0.0 ? 0.25 * std::sqrt(p) : 0.0;
}

// Cotangent of the angle opposite side `opp` in a triangle with sides a, b, opp (0 when degenerate).
double cot_opposite(double a, double b, double opp) {
  const double A = heron_area(a, b, opp);
  return A > 0.0 ? (a * a + b * b - opp * opp) / (4.0 * A) : 0.0;
}

// Half-edge side (face, corner): the side from corner k to corner k + 1.
struct Side {
  int f = -1, k = -1;
};

}  // namespace

bool IntrinsicDelaunayOptions::is_valid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(tolerance >= 0.0)) return fail("tolerance must be >= 0");
  if (max_flips_per_edge < 1) return fail("max_flips_per_edge must be >= 1");
  return true;
}

IntrinsicTriangulation extrinsic_triangulation(const Mesh& mesh) {
  IntrinsicTriangulation T;
  T.F = mesh.F();
  T.l.resize(mesh.num_faces(), 3);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) T.l(f, k) = (mesh.V().row(T.F(f, (k + 1) % 3)) - mesh.V().row(T.F(f, k))).norm();
  return T;
}

IntrinsicTriangulation intrinsic_delaunay(const Mesh& mesh, const IntrinsicDelaunayOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("IntrinsicDelaunayOptions: " + why);
  IntrinsicTriangulation T = extrinsic_triangulation(mesh);
  const int nf = mesh.num_faces();
  // twin(f, k): the other face's side on the same edge, for interior manifold edges with the two faces
  // oriented consistently (the side runs the other way there); -1 otherwise.
  std::vector<Side> twin(3 * static_cast<size_t>(nf));
  const std::unordered_set<int> non_manifold(mesh.non_manifold_edges().begin(), mesh.non_manifold_edges().end());
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int e = mesh.FE()(f, k);
      if (mesh.is_boundary_edge(e) || non_manifold.count(e)) continue;
      const int g = mesh.EF()(e, 0) == f ? mesh.EF()(e, 1) : mesh.EF()(e, 0);
      if (g < 0 || g == f) continue;
      for (int m = 0; m < 3; ++m)
        if (mesh.FE()(g, m) == e && T.F(g, m) == T.F(f, (k + 1) % 3) && T.F(g, (m + 1) % 3) == T.F(f, k))
          twin[3 * f + k] = {g, m};
    }
  auto tw = [&](int f, int k) -> Side& { return twin[3 * static_cast<size_t>(f) + k]; };
  auto delaunay_sum = [&](int f, int k) {
    const Side s = tw(f, k);
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3, m1 = (s.k + 1) % 3, m2 = (s.k + 2) % 3;
    return cot_opposite(T.l(f, k1), T.l(f, k2), T.l(f, k)) + cot_opposite(T.l(s.f, m1), T.l(s.f, m2), T.l(f, k));
  };
  auto degenerate = [&](int f) { return !(heron_area(T.l(f, 0), T.l(f, 1), T.l(f, 2)) > 0.0); };

  std::vector<Side> stack;
  std::vector<char> queued(3 * static_cast<size_t>(nf), 0);
  auto push = [&](int f, int k) {
    const Side s = tw(f, k);
    if (s.f < 0) return;
    // One entry per edge: the side of the lower face index.
    const Side key = (f < s.f || (f == s.f && k < s.k)) ? Side{f, k} : s;
    if (queued[3 * key.f + key.k]) return;
    queued[3 * key.f + key.k] = 1;
    stack.push_back(key);
  };
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) push(f, k);

  const long long max_flips = static_cast<long long>(options.max_flips_per_edge) * mesh.num_edges();
  while (!stack.empty() && T.flips < max_flips) {
    const Side a = stack.back();
    stack.pop_back();
    queued[3 * a.f + a.k] = 0;
    const Side b = tw(a.f, a.k);
    if (b.f < 0 || b.f == a.f || degenerate(a.f) || degenerate(b.f)) continue;
    if (delaunay_sum(a.f, a.k) >= -options.tolerance) continue;
    // Face f = (p, q, r) with side k from p to q; face g = (q, p, s) with side m from q to p. Lay the quad out
    // in the plane: p at the origin, q on the x axis, r above it and s below it. The new edge joins r and s.
    const int f = a.f, k = a.k, g = b.f, m = b.k;
    const int p = T.F(f, k), q = T.F(f, (k + 1) % 3), r = T.F(f, (k + 2) % 3), s = T.F(g, (m + 2) % 3);
    const double pq = T.l(f, k), qr = T.l(f, (k + 1) % 3), rp = T.l(f, (k + 2) % 3);
    const double ps = T.l(g, (m + 1) % 3), sq = T.l(g, (m + 2) % 3);
    const Side out_qr = tw(f, (k + 1) % 3), out_rp = tw(f, (k + 2) % 3);
    const Side out_ps = tw(g, (m + 1) % 3), out_sq = tw(g, (m + 2) % 3);
    // Two faces that share a second edge (around a vertex of degree 2) are left as they are: the flip would make
    // that edge join a face to itself.
    bool shared = false;
    for (const Side& o : {out_qr, out_rp, out_ps, out_sq}) shared = shared || o.f == f || o.f == g;
    if (shared) continue;
    const Eigen::Vector2d rr = third_corner(pq, rp, qr), ss = third_corner(pq, ps, sq);  // s mirrored below
    const double rs = std::hypot(rr.x() - ss.x(), rr.y() + ss.y());
    // New faces: f = (p, s, r) and g = (s, q, r), counter-clockwise like the quad (p, s, q, r).
    T.F.row(f) << p, s, r;
    T.l.row(f) << ps, rs, rp;
    T.F.row(g) << s, q, r;
    T.l.row(g) << sq, qr, rs;
    auto link = [&](int face, int side, Side other) {
      tw(face, side) = other;
      if (other.f >= 0) tw(other.f, other.k) = {face, side};
    };
    link(f, 0, out_ps);
    link(f, 2, out_rp);
    link(g, 0, out_sq);
    link(g, 1, out_qr);
    tw(f, 1) = {g, 2};
    tw(g, 2) = {f, 1};
    ++T.flips;
    // The quad's outer edges may have stopped being Delaunay.
    push(f, 0);
    push(f, 2);
    push(g, 0);
    push(g, 1);
  }
  return T;
}

Eigen::Vector2d third_corner(double base, double from_first, double from_second) {
  if (!(base > 0.0)) return Eigen::Vector2d::Zero();
  const double x = (base * base + from_first * from_first - from_second * from_second) / (2.0 * base);
  return {x, std::sqrt(std::max(0.0, from_first * from_first - x * x))};
}

Eigen::MatrixX3d half_cotangents(const IntrinsicTriangulation& T) {
  Eigen::MatrixX3d c(T.F.rows(), 3);
  for (int f = 0; f < T.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)  // the angle at corner k is opposite the side from k + 1 to k + 2
      c(f, k) = 0.5 * cot_opposite(T.l(f, k), T.l(f, (k + 2) % 3), T.l(f, (k + 1) % 3));
  return c;
}

Eigen::SparseMatrix<double> cotan_laplacian(const IntrinsicTriangulation& T, int num_vertices) {
  const Eigen::MatrixX3d c = half_cotangents(T);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(12 * static_cast<size_t>(T.F.rows()));
  for (int f = 0; f < T.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int j = T.F(f, (k + 1) % 3), l = T.F(f, (k + 2) % 3);
      const double w = c(f, k);
      if (w == 0.0) continue;
      t.emplace_back(j, l, -w);
      t.emplace_back(l, j, -w);
      t.emplace_back(j, j, w);
      t.emplace_back(l, l, w);
    }
  Eigen::SparseMatrix<double> L(num_vertices, num_vertices);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::VectorXd face_areas(const IntrinsicTriangulation& T) {
  Eigen::VectorXd a(T.F.rows());
  for (int f = 0; f < T.F.rows(); ++f) a[f] = heron_area(T.l(f, 0), T.l(f, 1), T.l(f, 2));
  return a;
}

double area_weighted_edge_length(const IntrinsicTriangulation& T) {
  const Eigen::VectorXd a = face_areas(T);
  const double total = a.sum();
  if (!(total > 0.0)) return 0.0;
  return a.dot(T.l.rowwise().sum()) / (3.0 * total);
}

}  // namespace hskel
