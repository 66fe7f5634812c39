#include "match_extremities.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "group_mirror_twins.h"
#include "hskel/core/assignment.h"
#include "hskel/core/error.h"
#include "hskel/geometry/gradient.h"
#include "hskel/geometry/vertex_normals.h"

namespace hskel {

namespace {

// Per face, A_f n_f . (grad d_a x grad d_b): the pair's orientation field, read by orientation_in_balls from
// any landmark.
Eigen::VectorXd orientation_field(const PoseGeometry& g, const Eigen::VectorXd& da,
                                  const Eigen::VectorXd& db) {
  const Mesh& m = *g.mesh;
  auto finite = [](double x) { return std::isfinite(x) ? x : 0.0; };
  const Eigen::MatrixX3d Ga = face_gradient(m, da.unaryExpr(finite));
  const Eigen::MatrixX3d Gb = face_gradient(m, db.unaryExpr(finite));
  const Eigen::MatrixX3d N = face_normals(m);
  Eigen::VectorXd c(m.num_faces());
  for (int f = 0; f < m.num_faces(); ++f) {
    double area = 0.0;  // weights only; any positive measure
    for (int k = 0; k < 3; ++k) area += g.ops.vertex_area[m.F()(f, k)];
    const Eigen::Vector3d ga = Ga.row(f), gb = Gb.row(f);
    c[f] = area * N.row(f).dot(ga.cross(gb));
  }
  return c;
}

std::vector<MirrorOrientation> orientation_in_balls(const PoseGeometry& g, const Eigen::VectorXd& ds,
                                                    const Eigen::VectorXd& field,
                                                    const std::vector<double>& radii) {
  const Mesh& m = *g.mesh;
  std::vector<double> value(radii.size(), 0.0), magnitude(radii.size(), 0.0);
  for (int f = 0; f < m.num_faces(); ++f) {
    const double d = (ds[m.F()(f, 0)] + ds[m.F()(f, 1)] + ds[m.F()(f, 2)]) / 3.0;
    for (size_t r = 0; r < radii.size(); ++r)
      if (d < radii[r]) value[r] += field[f], magnitude[r] += std::abs(field[f]);
  }
  std::vector<MirrorOrientation> out(radii.size());
  for (size_t r = 0; r < radii.size(); ++r)
    out[r] = {value[r], magnitude[r] > 0.0 ? std::abs(value[r]) / magnitude[r] : 0.0};
  return out;
}

}  // namespace

std::vector<MirrorOrientation> mirror_orientation(const PoseGeometry& g, const Eigen::VectorXd& ds,
                                                  const Eigen::VectorXd& da, const Eigen::VectorXd& db,
                                                  const std::vector<double>& radii) {
  return orientation_in_balls(g, ds, orientation_field(g, da, db), radii);
}

// A pose's assignment nearly ties for two extremities when swapping them raises its cost by less than this.
constexpr double kAmbiguity = 0.35;

// Weight of the cross-distance cue against the orientation votes: large enough to decide a human's feet,
// which read no clear orientation, not so large that it swaps a galloping horse's hooves (measured:
// docs/tuning-log.md).
constexpr double kCrossWeight = 5.0;

// A cluster of nearly tied extremities is assigned again when another permutation of its candidates has at
// most this fraction of the current one's pairwise-distance inconsistency.
constexpr double kClusterGain = 0.5;
// Clusters of nearly tied extremities of this many members are permuted (a pair is the mirror tests'; more
// than a handful is not enumerated).
constexpr int kClusterMin = 3, kClusterMax = 6;
// The candidates' persistence, as fractions of the reference's, tried in order while there are too few.
constexpr double kCandidatePersistence[] = {0.5, 0.25, 0.1};
// Two matched extremities closer than this fraction of their reference distance are on one limb.
constexpr double kCollapse = 0.5;

ReferenceExtremities reference_extremities(const PoseGeometry& ref, int ref_source,
                                           const std::vector<Extremity>& extremities, int quantiles,
                                           double mirror_tolerance, std::vector<Eigen::VectorXd> distances) {
  ReferenceExtremities r;
  r.geometry = &ref;
  r.extremities = extremities;
  if (!distances.empty() && distances.size() != extremities.size())
    throw InvalidInput("reference_extremities: " + std::to_string(distances.size()) +
                       " distance fields for " + std::to_string(extremities.size()) + " extremities");
  r.distance = std::move(distances);
  for (size_t i = 0; i < extremities.size(); ++i) {
    if (r.distance.size() <= i) r.distance.push_back(ref.geodesic->distance({extremities[i].vertex}));
    if (r.distance[i].size() != ref.mesh->num_vertices())
      throw InvalidInput("reference_extremities: a distance field has not one value per vertex");
    r.descriptor.push_back(distance_quantiles(ref, r.distance[i], quantiles));
  }
  r.from_source = ref.geodesic->distance({ref_source});
  std::map<int, std::vector<int>> groups;
  for (int i = 0; i < static_cast<int>(extremities.size()); ++i)
    groups[extremities[i].symmetry_group].push_back(i);
  static const std::vector<double> kScales{0.12, 0.15, 0.25, 0.35, 0.5, 0.75};
  // Twins within a group (any size: a horse's tail shares its hind hooves' distance to the nose): the two
  // members with the nearest descriptors, if within the tolerance, then the next two, and so on.
  std::vector<MirrorPair> pairs;  // the twins, then the alike pairs
  for (const auto& [g, members] : groups)
    for (const auto& [a, b] : nearest_descriptor_pairs(members, r.descriptor, mirror_tolerance)) {
      MirrorPair p;
      p.a = a, p.b = b;
      pairs.push_back(p);
    }
  // Pairs alike enough to be confused in a pose (ReferenceExtremities::alike_pairs).
  const size_t n_twins = pairs.size();
  {
    const double sr = std::sqrt(ref.area);
    for (int a = 0; a < static_cast<int>(extremities.size()); ++a)
      for (int b = a + 1; b < static_cast<int>(extremities.size()); ++b) {
        bool twin = false;
        for (size_t t = 0; t < n_twins; ++t) twin = twin || (pairs[t].a == a && pairs[t].b == b);
        if (twin) continue;
        const double ga = extremities[a].geodesic / sr, gb = extremities[b].geodesic / sr;
        const double s = std::abs(ga - gb) / std::max(std::min(ga, gb), 1e-12) +
                         (r.descriptor[a] - r.descriptor[b]).norm() /
                             std::max(std::min(r.descriptor[a].norm(), r.descriptor[b].norm()), 1e-300);
        if (!(s < 2.0 * kAmbiguity)) continue;
        MirrorPair p;
        p.a = a, p.b = b;
        pairs.push_back(p);
      }
  }
  // Seen from the source alone, a pair far from it can be unreadable: the source is then near the points
  // farthest from both twins, where their distance gradients turn parallel (a horse's nose for its hind
  // hooves, the top of a dancer's head for its hands). So the orientation is also read from every other
  // extremity. On a symmetric pose a landmark's own mirror twin reads the same sign (a reflection reverses
  // the orientation and swaps the pair), so no landmark has to be told from its twin first. Posed
  // asymmetrically, twins can read opposite signs (a dancer's hands for its feet, in most samba poses); the
  // votes then weigh how clear each reading is, and a human's feet stay the weak case.
  for (size_t k = 0; k < pairs.size(); ++k) {
    MirrorPair p = pairs[k];
    const Eigen::VectorXd field = orientation_field(ref, r.distance[p.a], r.distance[p.b]);
    // The clearest of the scales, times the smaller of the pair's distances to the landmark.
    auto clearest = [&](const Eigen::VectorXd& dl, double rr, double* scale, MirrorOrientation* orientation) {
      std::vector<double> radii;
      for (double s : kScales) radii.push_back(s * rr);
      const std::vector<MirrorOrientation> o = orientation_in_balls(ref, dl, field, radii);
      orientation->confidence = -1.0;
      for (size_t i = 0; i < o.size(); ++i)
        if (o[i].confidence > orientation->confidence) *scale = kScales[i], *orientation = o[i];
    };
    clearest(r.from_source, std::min(extremities[p.a].geodesic, extremities[p.b].geodesic), &p.scale,
             &p.orientation);
    for (int e = 0; e < static_cast<int>(extremities.size()); ++e) {
      if (e == p.a || e == p.b) continue;
      const Eigen::VectorXd& dl = r.distance[e];
      MirrorCue cue;
      cue.landmark = e;
      clearest(dl, std::min(dl[extremities[p.a].vertex], dl[extremities[p.b].vertex]), &cue.scale,
               &cue.orientation);
      p.cues.push_back(cue);
    }
    (k < n_twins ? r.mirror_pairs : r.alike_pairs).push_back(p);
  }
  return r;
}

namespace {

// separate_collapsed_matches without the throw: the number of reassignments, or nullopt (and `failure`) when
// no candidate fits.
std::optional<int> separate_or_fail(const Eigen::MatrixXd& cost, const Eigen::MatrixXd& reference_distance,
                                    const Eigen::MatrixXd& candidate_distance, double max_mismatch,
                                    const std::string& pose_name, std::vector<int>& assignment,
                                    double collapse, std::string* failure) {
  const int nr = static_cast<int>(cost.rows()), nc = static_cast<int>(cost.cols());
  if (static_cast<int>(assignment.size()) != nr || reference_distance.rows() != nr ||
      reference_distance.cols() != nr || candidate_distance.rows() != nc || candidate_distance.cols() != nc)
    throw InvalidInput("separate_collapsed_matches: matrix and assignment sizes do not match");
  for (int c : assignment)
    if (c < 0 || c >= nc) throw InvalidInput("separate_collapsed_matches: assignment out of range");
  auto ratio = [&](int i, int ci, int j, int cj) {
    const double dr = reference_distance(i, j);
    return dr > 0.0 ? candidate_distance(ci, cj) / dr : 1.0;
  };
  int moves = 0;
  for (int round = 0; round < nr; ++round) {  // each round separates one pair
    int wi = -1, wj = -1;
    double worst = collapse;
    for (int i = 0; i < nr; ++i)
      for (int j = i + 1; j < nr; ++j) {
        const double r = ratio(i, assignment[i], j, assignment[j]);
        if (r < worst) worst = r, wi = i, wj = j;
      }
    if (wi < 0) break;
    const int move = cost(wi, assignment[wi]) >= cost(wj, assignment[wj]) ? wi : wj;
    int best = -1;
    for (int c = 0; c < nc; ++c) {
      if (std::find(assignment.begin(), assignment.end(), c) != assignment.end() ||
          cost(move, c) > max_mismatch)
        continue;
      bool ok = true;
      for (int j = 0; j < nr && ok; ++j)
        if (j != move) ok = ratio(move, c, j, assignment[j]) >= collapse;
      if (ok && (best < 0 || cost(move, c) < cost(move, best))) best = c;
    }
    if (best < 0) {
      std::ostringstream msg;
      msg << pose_name << ": extremities " << wi << " and " << wj
          << " of the reference both match one limb of the "
          << "pose (their geodesic distance is " << worst
          << " of the reference's) and no other candidate fits; is "
          << "the source mapped onto the right place? (give it per pose: --pose-sources)";
      *failure = msg.str();
      return std::nullopt;
    }
    assignment[move] = best;
    ++moves;
  }
  return moves;
}

// The pose's candidate extremities and their costs against the reference's.
struct Candidates {
  std::vector<Extremity> extremity;
  std::vector<Eigen::VectorXd> distance;  // per candidate, its geodesic distance field
  Eigen::VectorXd from_source;
  Eigen::MatrixXd cost;       // reference extremities x candidates
  Eigen::MatrixXd ref_pair;   // between reference extremities, / sqrt(area)
  Eigen::MatrixXd cand_pair;  // between candidates, / sqrt(area)
};

// Candidates are detected with a lower persistence than the reference's extremities, lowered further (down to
// a tenth) while the pose has fewer than the reference: how prominent a short limb's Poisson maximum is
// depends on the pose and the triangulation. The assignment takes the best of them. nullopt (and `failure`)
// when there are fewer candidates than reference extremities.
std::optional<Candidates> find_candidates(const ReferenceExtremities& reference, const PoseGeometry& pose,
                                          int pose_source, const HarmonicFieldOptions& options, int quantiles,
                                          const std::string& pose_name, std::string* failure) {
  const PoseGeometry& ref = *reference.geometry;
  const std::vector<Extremity>& ref_ext = reference.extremities;
  Candidates c;
  HarmonicFieldOptions o = options;
  const Eigen::VectorXd p = poisson_field(*pose.mesh, pose.ops, pose_source, o);
  c.from_source = pose.geodesic->distance({pose_source});
  for (const double factor : kCandidatePersistence) {
    o.min_persistence = options.min_persistence * factor;
    c.extremity = find_extremities(*pose.mesh, pose.ops, p, pose_source, c.from_source, o);
    if (c.extremity.size() >= ref_ext.size()) break;
  }
  const int nr = static_cast<int>(ref_ext.size()), nc = static_cast<int>(c.extremity.size());
  if (nc < nr) {
    std::ostringstream msg;
    msg << pose_name << ": found " << nc << " extremities but the reference has " << nr
        << "; the poses cannot be given the same boundary constraints (is it the same character? a limb "
           "touching the body merges two extremities)";
    *failure = msg.str();
    return std::nullopt;
  }
  const double sr = std::sqrt(ref.area), sp = std::sqrt(pose.area);
  std::vector<Eigen::VectorXd> pose_q(nc);
  c.distance.resize(nc);
  for (int j = 0; j < nc; ++j) {
    c.distance[j] = pose.geodesic->distance({c.extremity[j].vertex});
    pose_q[j] = distance_quantiles(pose, c.distance[j], quantiles);
  }
  c.cost.resize(nr, nc);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nc; ++j) {
      const double gi = ref_ext[i].geodesic / sr, gj = c.extremity[j].geodesic / sp;
      c.cost(i, j) = std::abs(gj - gi) / std::max(gi, 1e-12) +
                     (pose_q[j] - reference.descriptor[i]).norm() / reference.descriptor[i].norm();
    }
  c.ref_pair.resize(nr, nr);
  c.cand_pair.resize(nc, nc);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nr; ++j) c.ref_pair(i, j) = reference.distance[i][ref_ext[j].vertex] / sr;
  for (int i = 0; i < nc; ++i)
    for (int j = 0; j < nc; ++j) c.cand_pair(i, j) = c.distance[i][c.extremity[j].vertex] / sp;
  return c;
}

double largest_cost(const Eigen::MatrixXd& cost, const std::vector<int>& col) {
  double m = 0.0;
  for (int i = 0; i < static_cast<int>(col.size()); ++i) m = std::max(m, cost(i, col[i]));
  return m;
}

// Near ties across symmetry groups: a cow's two hind hooves and its tail are about as far from the nose, with
// alike descriptors, and when a pose raises the tail each of the three fits each candidate nearly as well;
// the assignment can then make a cycle of three, which no swap of two mends. Extremities are clustered when
// each could take the other's candidate within kAmbiguity of its own cost; in a cluster of 3 to 6 with
// members of more than one symmetry group (a pair is the mirror tests') every permutation of the cluster's
// candidates within kAmbiguity of the assignment's cost is scored by the summed squared difference of its
// geodesic distances (to the other extremities and within the cluster) from the reference's, and the best
// replaces the assignment if it has at most kClusterGain of that sum. Mirror twins in a cluster are ordered
// again by the mirror tests. Returns true when `col` changed.
bool resolve_near_ties(const std::vector<Extremity>& ref_ext, const Candidates& c, double max_mismatch,
                       std::vector<int>& col) {
  const Eigen::MatrixXd& cost = c.cost;
  const int nr = static_cast<int>(col.size());
  std::vector<int> root(nr);
  std::iota(root.begin(), root.end(), 0);
  std::function<int(int)> find = [&](int x) { return root[x] == x ? x : root[x] = find(root[x]); };
  for (int i = 0; i < nr; ++i)
    for (int k = i + 1; k < nr; ++k)
      if (cost(i, col[k]) < cost(i, col[i]) + kAmbiguity && cost(k, col[i]) < cost(k, col[k]) + kAmbiguity &&
          cost(i, col[k]) <= max_mismatch && cost(k, col[i]) <= max_mismatch)
        root[find(i)] = find(k);
  bool moved = false;
  for (int r0 = 0; r0 < nr; ++r0) {
    std::vector<int> members;
    for (int i = 0; i < nr; ++i)
      if (find(i) == r0) members.push_back(i);
    const int m = static_cast<int>(members.size());
    if (m < kClusterMin || m > kClusterMax) continue;
    bool groups = false;
    for (int i : members) groups |= ref_ext[i].symmetry_group != ref_ext[members[0]].symmetry_group;
    if (!groups) continue;
    auto inconsistency = [&](const std::vector<int>& taken) {  // taken[a]: the candidate of members[a]
      double e = 0.0;
      for (int a = 0; a < m; ++a) {
        const int i = members[a];
        for (int x = 0; x < nr; ++x)
          if (find(x) != r0) e += std::pow(c.ref_pair(i, x) - c.cand_pair(taken[a], col[x]), 2);
        for (int b = a + 1; b < m; ++b)
          e += std::pow(c.ref_pair(i, members[b]) - c.cand_pair(taken[a], taken[b]), 2);
      }
      return e;
    };
    std::vector<int> now;
    double unary = 0.0;
    for (int i : members) now.push_back(col[i]), unary += cost(i, col[i]);
    const double e0 = inconsistency(now);
    std::vector<int> perm = now, best = now;
    std::sort(perm.begin(), perm.end());
    double best_e = e0;
    do {
      double u = 0.0;
      bool fits = true;
      for (int a = 0; a < m; ++a)
        u += cost(members[a], perm[a]), fits &= cost(members[a], perm[a]) <= max_mismatch;
      if (!fits || u > unary + kAmbiguity) continue;
      const double e = inconsistency(perm);
      if (e < best_e) best_e = e, best = perm;
    } while (std::next_permutation(perm.begin(), perm.end()));
    if (best != now && best_e < kClusterGain * e0) {
      for (int a = 0; a < m; ++a) col[members[a]] = best[a];
      moved = true;
    }
  }
  return moved;
}

// Left and right (the header's "mirror twins"): each mirror pair, and each alike pair whose assignment nearly
// ties, keeps or swaps its candidates by the orientation votes of the landmarks and the cross distances to
// the pairs settled before it. Returns the number of swaps.
int settle_mirror_pairs(const ReferenceExtremities& reference, const PoseGeometry& pose, const Candidates& c,
                        std::vector<int>& col) {
  const Eigen::MatrixXd& cost = c.cost;
  const std::vector<Extremity>& cand = c.extremity;
  const int nr = static_cast<int>(col.size());
  int swaps = 0;
  // The orientation vote of a pair as assigned now: each landmark votes for its reading, weighted by how
  // clear the orientation is there on the reference and on the pose; > 0 keeps the assignment, < 0 swaps it.
  auto orientation_vote = [&](const MirrorPair& mp) {
    const int i = mp.a, j = mp.b;
    const Eigen::VectorXd field = orientation_field(pose, c.distance[col[i]], c.distance[col[j]]);
    const double rk = mp.scale * std::min(cand[col[i]].geodesic, cand[col[j]].geodesic);
    const MirrorOrientation ok = orientation_in_balls(pose, c.from_source, field, {rk})[0];
    double vote =
        mp.orientation.confidence * ok.confidence * (mp.orientation.value * ok.value < 0.0 ? -1.0 : 1.0);
    for (const MirrorCue& cue : mp.cues) {
      const Eigen::VectorXd& dl = c.distance[col[cue.landmark]];
      const double rl = cue.scale * std::min(dl[cand[col[i]].vertex], dl[cand[col[j]].vertex]);
      const MirrorOrientation ol = orientation_in_balls(pose, dl, field, {rl})[0];
      vote +=
          cue.orientation.confidence * ol.confidence * (cue.orientation.value * ol.value < 0.0 ? -1.0 : 1.0);
    }
    return vote;
  };
  // Which pairs are tested, in which order (an extremity is tested once): first the mirror twins, and the
  // alike pairs of two extremities that have no twin (a human's hands, when their descriptors differ by more
  // than the mirror tolerance on the reference), clearest vote first; then the other alike pairs whose
  // assignment nearly ties, most ambiguous first.
  std::vector<bool> in_twins(nr, false);
  for (const MirrorPair& mp : reference.mirror_pairs) in_twins[mp.a] = in_twins[mp.b] = true;
  struct Test {
    double key;
    const MirrorPair* pair;
    bool settles;  // decided like a twin pair, then a landmark for the cross distances of the pairs after it
    double vote;   // its orientation vote on the assignment before any swap (NaN: not computed)
  };
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  std::vector<Test> tests;
  for (const MirrorPair& mp : reference.mirror_pairs) {
    const double v = orientation_vote(mp);
    tests.push_back({-std::abs(v), &mp, true, v});
  }
  std::vector<Test> later;
  for (const MirrorPair& mp : reference.alike_pairs) {
    const double swap_cost =
        cost(mp.a, col[mp.b]) + cost(mp.b, col[mp.a]) - cost(mp.a, col[mp.a]) - cost(mp.b, col[mp.b]);
    if (!(swap_cost < kAmbiguity)) continue;
    if (!in_twins[mp.a] && !in_twins[mp.b]) {
      const double v = orientation_vote(mp);
      tests.push_back({-std::abs(v), &mp, true, v});
    } else {
      later.push_back({swap_cost, &mp, false, unknown});
    }
  }
  auto by_key = [](const Test& x, const Test& y) { return x.key < y.key; };
  std::stable_sort(tests.begin(), tests.end(), by_key);
  std::stable_sort(later.begin(), later.end(), by_key);
  tests.insert(tests.end(), later.begin(), later.end());
  // Cross distances: a reflection swaps both members of every pair, so the geodesic distances from a pair's
  // members to a settled pair's (isometry-invariant) tell a straight assignment from a crossed one relative
  // to it; the orientation cannot where it is unclear (a human's feet seen from its head). For pair (i, j),
  // over the members c of the pairs settled before it, S = sum (d0(i, c) - d(i, c))^2 + (d0(j, c) - d(j,
  // c))^2 (distances over sqrt(area)), W the same with i and j swapped, and the vote gains kCrossWeight (W -
  // S) / (W + S). Squared, S - W is -2 sum (d0(i, c) - d0(j, c)) (d(i, c) - d(j, c)): which member is nearer
  // each landmark, on the reference and on the pose; sums of absolute differences tie whenever every distance
  // of the pose is beyond (or short of) both of the reference's.
  std::vector<bool> tested(nr, false);
  std::vector<const MirrorPair*> settled;
  for (const Test& t : tests) {
    const MirrorPair& mp = *t.pair;
    const int i = mp.a, j = mp.b;
    if (tested[i] || tested[j]) continue;
    tested[i] = tested[j] = true;
    // A swap before this test changes the landmarks' assignment, and so the vote; otherwise the one from
    // ordering.
    double vote = swaps > 0 || std::isnan(t.vote) ? orientation_vote(mp) : t.vote;
    double straight = 0.0, swapped = 0.0;
    for (const MirrorPair* other : settled)
      for (int x : {other->a, other->b}) {
        const double rix = c.ref_pair(i, x), rjx = c.ref_pair(j, x);
        const double pix = c.cand_pair(col[i], col[x]), pjx = c.cand_pair(col[j], col[x]);
        straight += (rix - pix) * (rix - pix) + (rjx - pjx) * (rjx - pjx);
        swapped += (rix - pjx) * (rix - pjx) + (rjx - pix) * (rjx - pix);
      }
    if (straight + swapped > 0.0) vote += kCrossWeight * (swapped - straight) / (swapped + straight);
    if (vote < 0.0) {
      std::swap(col[i], col[j]);
      ++swaps;
    }
    if (t.settles) settled.push_back(&mp);
  }
  return swaps;
}

}  // namespace

int separate_collapsed_matches(const Eigen::MatrixXd& cost, const Eigen::MatrixXd& reference_distance,
                               const Eigen::MatrixXd& candidate_distance, double max_mismatch,
                               const std::string& pose_name, std::vector<int>& assignment, double collapse) {
  std::string failure;
  const std::optional<int> moves = separate_or_fail(cost, reference_distance, candidate_distance,
                                                    max_mismatch, pose_name, assignment, collapse, &failure);
  if (!moves) throw InvalidInput(failure);
  return *moves;
}

ExtremityMatchOutcome try_match_extremities(const ReferenceExtremities& reference, const PoseGeometry& pose,
                                            int pose_source, const HarmonicFieldOptions& options,
                                            double max_mismatch, const std::string& pose_name,
                                            int quantiles) {
  ExtremityMatchOutcome outcome;
  std::optional<Candidates> c =
      find_candidates(reference, pose, pose_source, options, quantiles, pose_name, &outcome.failure);
  if (!c) return outcome;
  const std::vector<Extremity>& ref_ext = reference.extremities;
  const int nr = static_cast<int>(ref_ext.size());
  std::vector<int> col = min_cost_assignment(c->cost);
  col.resize(nr);
  ExtremityMatch out;
  out.max_mismatch = largest_cost(c->cost, col);
  for (int i = 0; i < nr; ++i)
    if (c->cost(i, col[i]) > max_mismatch) {
      std::ostringstream msg;
      msg << pose_name << ": extremity " << i << " of the reference (vertex " << ref_ext[i].vertex
          << ") has no counterpart: best relative mismatch " << c->cost(i, col[i]) << " > " << max_mismatch
          << " (are the poses of one character, and near-isometric?)";
      outcome.failure = msg.str();
      return outcome;
    }
  // Two extremities on one limb (a pose whose mapped source sat on the back of its head can have both hands'
  // constraints on one hand; the harmonic function then has no maximum at one of them).
  const std::optional<int> separated = separate_or_fail(c->cost, c->ref_pair, c->cand_pair, max_mismatch,
                                                        pose_name, col, kCollapse, &outcome.failure);
  if (!separated) return outcome;
  out.separated = *separated;
  if (out.separated > 0) out.max_mismatch = std::max(out.max_mismatch, largest_cost(c->cost, col));
  if (resolve_near_ties(ref_ext, *c, max_mismatch, col)) out.max_mismatch = largest_cost(c->cost, col);
  out.mirror_swaps = settle_mirror_pairs(reference, pose, *c, col);
  out.vertices.resize(nr);
  for (int i = 0; i < nr; ++i) {
    out.vertices[i] = c->extremity[col[i]].vertex;
    out.distance.push_back(std::move(c->distance[col[i]]));
  }
  out.from_source = std::move(c->from_source);
  outcome.match = std::move(out);
  return outcome;
}

ExtremityMatch match_extremities(const ReferenceExtremities& reference, const PoseGeometry& pose,
                                 int pose_source, const HarmonicFieldOptions& options, double max_mismatch,
                                 const std::string& pose_name, int quantiles) {
  ExtremityMatchOutcome outcome =
      try_match_extremities(reference, pose, pose_source, options, max_mismatch, pose_name, quantiles);
  if (!outcome.match) throw InvalidInput(outcome.failure);
  return std::move(*outcome.match);
}

}  // namespace hskel
