#include "hskel/synth/synthetic_figure.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "hskel/core/error.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/synth/marching_tetrahedra.h"

namespace hskel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBlend = 0.04;         // smooth-min blend radius
constexpr double kMinGap = 0.07;        // smallest surface gap between capsules that share no joint
constexpr double kMinExitCosine = 0.5;  // a limb leaves the torso at >= 30 degrees from its surface
constexpr int kMeshAttempts = 6;
constexpr double kMaxCell = 0.0625;  // largest grid cell against the thinnest capsule (radius 0.05)
constexpr double kRefine = 0.85;

double deg(double d) { return d * kPi / 180.0; }

// Uniform in [0, 1) from the raw 32-bit output: std::uniform_real_distribution is not specified exactly,
// and the figure must be the same on every standard library.
double uniform(std::mt19937& rng) { return static_cast<double>(rng()) / 4294967296.0; }

// Closest distance between segments [p1, q1] and [p2, q2] (Ericson, Real-Time Collision Detection, 5.1.9).
double segment_segment_distance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double eps = 1e-20;
  double s = 0.0, t = 0.0;
  if (a <= eps && e <= eps) return r.norm();
  if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// Polynomial smooth minimum (Quilez): equals min(a, b) when |a - b| >= k, and is at most k/4 below it.
double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * k * h * h;
}

double capsule_union(const std::vector<SyntheticCapsule>& capsules, double blend, const Eigen::Vector3d& x) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < capsules.size(); ++i) {
    const double di = point_segment_distance(x, capsules[i].a, capsules[i].b) - capsules[i].radius;
    d = i == 0 ? di : smooth_min(d, di, blend);
  }
  return d;
}

// ---------------------------------------------------------------------------------------------------------
// Rest skeleton. Nodes are in topological order (parent first). The bone of node c is parent(c) -> c.

struct Node {
  std::string name;
  int parent = -1;
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  double radius = 0.0;      // capsule radius of the bone; 0: a rigid offset inside the torso (no capsule)
  double bend_scale = 0.0;  // the bone rotates about its parent joint by up to bend_scale * max_bend
  Eigen::Vector3d hinge = Eigen::Vector3d::Zero();  // rest-frame hinge axis (used with hinge_joints)
  bool hinge_both_ways = false;                     // a hinge that bends either way (tail)
  bool joint = true;     // exported joint; false for a chain end (its surface tip is exported instead)
  int chain = -1;        // -1: the torso bone; 0: neck and head; 1..: limbs
  int chain_index = -1;  // position of the bone in its chain (0 = first, leaves the torso)
};

struct Rig {
  std::vector<Node> nodes;
  int torso = -1;         // node whose bone is the torso (chest)
  std::vector<int> ends;  // chain ends: the head first, then the limbs
  std::vector<std::string> tip_names;
};

int add_node(Rig& rig, Node node) {
  rig.nodes.push_back(std::move(node));
  return static_cast<int>(rig.nodes.size()) - 1;
}

// A chain of `bones` capsules from a rigid root offset inside the torso.
void add_chain(Rig& rig, const std::string& prefix, const std::vector<std::string>& joint_names, int attach,
               const Eigen::Vector3d& root_offset, const Eigen::Vector3d& direction, double bone_length,
               int bones, double radius, int chain, const Eigen::Vector3d& hinge, bool hinge_both_ways) {
  Node root;
  root.name = prefix + joint_names[0];
  root.parent = attach;
  root.rest = rig.nodes[static_cast<std::size_t>(attach)].rest + root_offset;
  int previous = add_node(rig, root);
  for (int b = 0; b < bones; ++b) {
    Node n;
    const bool end = b + 1 == bones;
    n.name = end ? prefix + "end" : prefix + joint_names[static_cast<std::size_t>(b + 1)];
    n.parent = previous;
    n.rest = rig.nodes[static_cast<std::size_t>(previous)].rest + bone_length * direction;
    n.radius = radius;
    n.bend_scale = 1.0;
    n.hinge = b == 0 ? Eigen::Vector3d::Zero() : hinge;  // hips and shoulders are ball joints
    n.hinge_both_ways = hinge_both_ways;
    n.joint = !end;
    n.chain = chain;
    n.chain_index = b;
    previous = add_node(rig, n);
  }
  rig.ends.push_back(previous);
  rig.tip_names.push_back(prefix + "tip");
}

Rig build_rig(const SyntheticFigureOptions& options) {
  Rig rig;
  Node pelvis;
  pelvis.name = "pelvis";
  pelvis.rest = {0.0, 0.5, 0.0};
  const int ip = add_node(rig, pelvis);

  Node chest;
  chest.name = "chest";
  chest.parent = ip;
  chest.rest = {0.0, 0.76, 0.0};
  chest.radius = 0.12;
  chest.bend_scale = 0.4;
  chest.hinge = {1.0, 0.0, 0.0};
  chest.hinge_both_ways = true;
  rig.torso = add_node(rig, chest);

  Node neck;  // rigid, inside the top of the torso
  neck.name = "neck";
  neck.parent = rig.torso;
  neck.rest = {0.0, 0.86, 0.0};
  const int in = add_node(rig, neck);

  Node head;
  head.name = "head";
  head.parent = in;
  head.rest = {0.0, 1.05, 0.0};
  head.radius = 0.05;
  head.bend_scale = 0.5;
  head.chain = 0;
  head.chain_index = 0;
  const int ih = add_node(rig, head);

  Node head_end;  // the head: a capsule pointing forward and up, its far end is the nose
  head_end.name = "head_end";
  head_end.parent = ih;
  head_end.rest = head.rest + 0.1 * Eigen::Vector3d(0.0, std::sin(deg(30.0)), std::cos(deg(30.0)));
  head_end.radius = 0.07;
  head_end.bend_scale = 0.4;
  head_end.hinge = {1.0, 0.0, 0.0};
  head_end.hinge_both_ways = true;
  head_end.joint = false;
  head_end.chain = 0;
  head_end.chain_index = 1;
  rig.ends.push_back(add_node(rig, head_end));
  rig.tip_names.push_back("head_tip");

  const int bones = options.bones_per_limb;
  const double length = bones == 2 ? 0.25 : 0.2;
  const std::vector<std::string> leg = {"hip", "knee", "ankle"}, arm = {"shoulder", "elbow", "wrist"},
                                 tail = {"base", "mid", "distal"};
  int chain = 1;
  for (int side : {+1, -1}) {
    const Eigen::Vector3d dir(side * std::sin(deg(15.0)), -std::cos(deg(15.0)), 0.0);
    // Knees bend backwards: the hinge is +x made perpendicular to the (spread) leg, and a positive rotation
    // about it turns the leg towards -z. A hinge must be perpendicular to its bone, or the rotation would
    // sweep a cone instead of bending by the drawn angle.
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d hinge = (x - x.dot(dir) * dir).normalized();
    add_chain(rig, side > 0 ? "leg_l_" : "leg_r_", leg, ip, {side * 0.1, -0.03, 0.0}, dir, length, bones,
              0.06, chain++, hinge, false);
  }
  if (options.num_limbs == 4) {
    for (int side : {+1, -1}) {
      const Eigen::Vector3d dir(side * std::cos(deg(20.0)), -std::sin(deg(20.0)), 0.0);
      // Elbows bend forwards: the hinge a = dir x z turns dir towards +z.
      const Eigen::Vector3d hinge = dir.cross(Eigen::Vector3d::UnitZ()).normalized();
      add_chain(rig, side > 0 ? "arm_l_" : "arm_r_", arm, rig.torso, {side * 0.1, 0.04, 0.0}, dir, length,
                bones, 0.055, chain++, hinge, false);
    }
  } else if (options.num_limbs == 3) {
    const Eigen::Vector3d dir(0.0, -std::sin(deg(10.0)), -std::cos(deg(10.0)));
    add_chain(rig, "tail_", tail, ip, {0.0, 0.06, -0.1}, dir, length, bones, 0.055, chain++, {1.0, 0.0, 0.0},
              true);
  }
  return rig;
}

// ---------------------------------------------------------------------------------------------------------
// Posing.

struct Posed {
  std::vector<Eigen::Vector3d> position;  // per node
  std::vector<SyntheticCapsule> capsules;
  std::vector<int> capsule_node;  // the node whose bone each capsule is
};

// Forward kinematics: the bone of node c has world rotation W_c = W_parent(c) * Q_c, and
// x_c = x_parent(c) + W_c (rest_c - rest_parent(c)); rigid offsets have Q = I, the root has W = I.
Posed forward_kinematics(const Rig& rig, const std::vector<Eigen::Matrix3d>& Q) {
  const std::size_t n = rig.nodes.size();
  Posed out;
  out.position.resize(n);
  std::vector<Eigen::Matrix3d> W(n, Eigen::Matrix3d::Identity());
  for (std::size_t c = 0; c < n; ++c) {
    const Node& node = rig.nodes[c];
    if (node.parent < 0) {
      out.position[c] = node.rest;
      continue;
    }
    const auto p = static_cast<std::size_t>(node.parent);
    W[c] = W[p] * Q[c];
    out.position[c] = out.position[p] + W[c] * (node.rest - rig.nodes[p].rest);
    if (node.radius > 0.0) {
      out.capsules.push_back({out.position[p], out.position[c], node.radius});
      out.capsule_node.push_back(static_cast<int>(c));
    }
  }
  return out;
}

// Parameter in [0, 1] where the axis of the first bone [a, b] of a chain gets farther than `distance` from
// the torso axis (bisection: the distance to a segment is convex along a line and a is closer, so the closer
// part is one interval starting at 0). 1 when it never does.
double leave_parameter(const SyntheticCapsule& bone, const SyntheticCapsule& torso, double distance) {
  auto away = [&](double t) {
    return point_segment_distance(bone.a + t * (bone.b - bone.a), torso.a, torso.b) >= distance;
  };
  if (!away(1.0)) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (away(mid) ? hi : lo) = mid;
  }
  return hi;
}

// True when no two capsules that share no joint come within kMinGap of each other and every chain leaves
// the torso at a clear angle. The first bone of a chain starts inside the torso, where it necessarily
// blends with the torso and with the chains next to it (shoulders next to the neck, hips next to the tail):
// against the torso only its far end and its exit angle are checked, and against the other capsules only
// its part whose cross-section ball is clear of the torso.
bool pose_is_clear(const Rig& rig, const Posed& posed) {
  const std::size_t m = posed.capsules.size();
  std::vector<const Node*> node(m);
  int torso = -1;
  for (std::size_t i = 0; i < m; ++i) {
    node[i] = &rig.nodes[static_cast<std::size_t>(posed.capsule_node[i])];
    if (posed.capsule_node[i] == rig.torso) torso = static_cast<int>(i);
  }
  const SyntheticCapsule& T = posed.capsules[static_cast<std::size_t>(torso)];
  std::vector<SyntheticCapsule> exposed(posed.capsules);
  for (std::size_t i = 0; i < m; ++i) {
    if (node[i]->chain_index != 0) continue;
    const SyntheticCapsule& c = posed.capsules[i];
    if (point_segment_distance(c.b, T.a, T.b) - c.radius - T.radius < kMinGap) return false;
    const Eigen::Vector3d q = c.a + leave_parameter(c, T, T.radius) * (c.b - c.a);
    const Eigen::Vector3d ab = T.b - T.a;
    const double s = std::clamp((q - T.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector3d normal = (q - (T.a + s * ab)).normalized();
    if ((c.b - c.a).normalized().dot(normal) < kMinExitCosine) return false;
    exposed[i].a = c.a + leave_parameter(c, T, T.radius + c.radius) * (c.b - c.a);
  }
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      const int ni = posed.capsule_node[i], nj = posed.capsule_node[j];
      const int pi = node[i]->parent, pj = node[j]->parent;
      if (ni == pj || nj == pi || pi == pj) continue;  // the two bones share a joint
      const bool i_torso = static_cast<int>(i) == torso, j_torso = static_cast<int>(j) == torso;
      if ((i_torso && node[j]->chain_index == 0) || (j_torso && node[i]->chain_index == 0))
        continue;  // above
      const SyntheticCapsule& a = exposed[i];
      const SyntheticCapsule& b = exposed[j];
      if (segment_segment_distance(a.a, a.b, b.a, b.b) - a.radius - b.radius < kMinGap) return false;
    }
  return true;
}

Eigen::Matrix3d draw_rotation(const Node& node, const Node& parent, const SyntheticFigureOptions& options,
                              double scale, std::mt19937& rng) {
  // Always three draws per bone, so one bone's choices never shift another's.
  const double u_angle = uniform(rng), u_axis = uniform(rng), u_sign = uniform(rng);
  const double angle = deg(options.max_bend_degrees) * node.bend_scale * scale * (0.25 + 0.75 * u_angle);
  const Eigen::Vector3d d = (node.rest - parent.rest).normalized();
  Eigen::Vector3d axis;
  double sign = 1.0;
  if (options.hinge_joints && node.hinge.squaredNorm() > 0.0) {
    axis = node.hinge;
    if (node.hinge_both_ways && u_sign < 0.5) sign = -1.0;
  } else {
    const Eigen::Vector3d e1 = d.unitOrthogonal(), e2 = d.cross(e1);
    const double a = 2.0 * kPi * u_axis;
    axis = std::cos(a) * e1 + std::sin(a) * e2;
  }
  return Eigen::AngleAxisd(sign * angle, axis).toRotationMatrix();
}

Posed draw_pose(const Rig& rig, const SyntheticFigureOptions& options, bool rest, std::mt19937& rng,
                int* attempts) {
  const std::size_t n = rig.nodes.size();
  std::vector<Eigen::Matrix3d> Q(n, Eigen::Matrix3d::Identity());
  *attempts = 1;
  if (rest) return forward_kinematics(rig, Q);
  double scale = 1.0;
  for (int attempt = 0;; ++attempt) {
    *attempts = attempt + 1;
    if (attempt > 0 && attempt % 200 == 0) scale *= 0.8;
    for (std::size_t c = 0; c < n; ++c) {
      const Node& node = rig.nodes[c];
      if (node.bend_scale > 0.0)
        Q[c] = draw_rotation(node, rig.nodes[static_cast<std::size_t>(node.parent)], options, scale, rng);
    }
    Posed posed = forward_kinematics(rig, Q);
    // scale -> 0 tends to the rest pose, which is clear, so this terminates.
    if (pose_is_clear(rig, posed) || scale < 1e-6) return posed;
  }
}

double min_angle_degrees(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  double best = 180.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = V.row(F(f, k)), b = V.row(F(f, (k + 1) % 3)), c = V.row(F(f, (k + 2) % 3));
      const Eigen::Vector3d u = b - a, v = c - a;
      best = std::min(best, std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / kPi);
    }
  return best;
}

bool closed_genus_zero(const Mesh& mesh) {
  const MeshReport& r = mesh.report();
  return r.boundary_loops == 0 && r.non_manifold_edges == 0 && r.non_manifold_vertices == 0 &&
         r.components == 1 && r.euler_characteristic == 2 && r.unreferenced_vertices == 0 &&
         r.degenerate_faces == 0;
}

// Faces whose normal does not point along grad phi (folded over by the relaxation on a too coarse grid).
int inverted_faces(const Mesh& mesh, const ImplicitFunction& phi, double cell) {
  const double h = 1e-4 * cell;
  int inverted = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V().row(mesh.F()(f, 0)), b = mesh.V().row(mesh.F()(f, 1)),
                          c = mesh.V().row(mesh.F()(f, 2));
    const Eigen::Vector3d x = (a + b + c) / 3.0;
    Eigen::Vector3d g;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d p = x, m = x;
      p[k] += h;
      m[k] -= h;
      g[k] = phi(p) - phi(m);
    }
    inverted += (b - a).cross(c - a).dot(g) <= 0.0;
  }
  return inverted;
}

std::string format(const char* fmt, double a, double b = 0.0) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, a, b);
  return buffer;
}

}  // namespace

bool SyntheticFigureOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (num_limbs < 2 || num_limbs > 4)
    return fail("num_limbs must be in 2..4, got " + std::to_string(num_limbs));
  if (bones_per_limb < 2 || bones_per_limb > 3)
    return fail("bones_per_limb must be in 2..3, got " + std::to_string(bones_per_limb));
  if (num_poses < 1 || num_poses > 1000)
    return fail("num_poses must be in 1..1000, got " + std::to_string(num_poses));
  if (!(max_bend_degrees >= 0.0 && max_bend_degrees <= 90.0))
    return fail("max_bend_degrees must be in [0, 90], got " + std::to_string(max_bend_degrees));
  if (!(cell_size >= 0.008 && cell_size <= 0.05))
    return fail("cell_size must be in [0.008, 0.05] (figure height ~1, limb radius 0.055), got " +
                std::to_string(cell_size));
  if (!(cell_jitter >= 0.0 && cell_jitter <= 0.5))
    return fail("cell_jitter must be in [0, 0.5], got " + std::to_string(cell_jitter));
  if (cell_size * (1.0 + cell_jitter) > kMaxCell * (1.0 + 1e-12))
    return fail("the largest jittered cell, cell_size * (1 + cell_jitter) = " +
                std::to_string(cell_size * (1.0 + cell_jitter)) + ", must be <= " + std::to_string(kMaxCell) +
                " so that the thinnest capsule (radius 0.05) is resolved");
  if (relax_iterations < 0 || relax_iterations > 100)
    return fail("relax_iterations must be in 0..100, got " + std::to_string(relax_iterations));
  return true;
}

double SyntheticFigure::signed_distance(int pose, const Eigen::Vector3d& x) const {
  if (pose < 0 || pose >= static_cast<int>(poses.size()))
    throw InvalidInput("signed_distance: pose " + std::to_string(pose) + " does not exist (figure has " +
                       std::to_string(poses.size()) + " poses)");
  return capsule_union(poses[static_cast<std::size_t>(pose)].capsules, blend_radius, x);
}

SyntheticFigure synthetic_figure(const SyntheticFigureOptions& options, const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("synthetic_figure: " + why);

  const Rig rig = build_rig(options);
  SyntheticFigure figure;
  figure.blend_radius = kBlend;
  std::vector<int> joint_of_node(rig.nodes.size(), -1);
  for (std::size_t c = 0; c < rig.nodes.size(); ++c) {
    const Node& node = rig.nodes[c];
    if (!node.joint) continue;
    joint_of_node[c] = static_cast<int>(figure.joint_names.size());
    figure.joint_names.push_back(node.name);
    figure.parents.push_back(node.parent < 0 ? -1 : joint_of_node[static_cast<std::size_t>(node.parent)]);
  }
  figure.tip_names = rig.tip_names;
  for (int e : rig.ends)
    figure.tip_joints.push_back(
        joint_of_node[static_cast<std::size_t>(rig.nodes[static_cast<std::size_t>(e)].parent)]);

  // Separate streams: the poses do not depend on the meshing (cell size, retries).
  std::mt19937 pose_rng(options.seed);
  std::mt19937 grid_rng(options.seed ^ 0x9E3779B9u);
  const int J = static_cast<int>(figure.joint_names.size());
  const int num_tips = static_cast<int>(rig.ends.size());

  reporter.progress("synth", 0.0);
  for (int k = 0; k < options.num_poses; ++k) {
    int attempts = 0;
    const Posed posed = draw_pose(rig, options, k == 0, pose_rng, &attempts);
    reporter.debug("synth: pose " + std::to_string(k) + " drawn after " + std::to_string(attempts) +
                   " attempt(s)");
    SyntheticPose pose;
    pose.capsules = posed.capsules;
    pose.joints.resize(J, 3);
    for (std::size_t c = 0; c < rig.nodes.size(); ++c)
      if (joint_of_node[c] >= 0) pose.joints.row(joint_of_node[c]) = posed.position[c].transpose();
    pose.tips.resize(num_tips, 3);
    pose.ends.resize(num_tips, 3);
    for (int t = 0; t < num_tips; ++t) {
      const auto e = static_cast<std::size_t>(rig.ends[static_cast<std::size_t>(t)]);
      const auto p = static_cast<std::size_t>(rig.nodes[e].parent);
      const Eigen::Vector3d dir = (posed.position[e] - posed.position[p]).normalized();
      pose.ends.row(t) = posed.position[e].transpose();
      pose.tips.row(t) = (posed.position[e] + rig.nodes[e].radius * dir).transpose();
    }

    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const auto& c : pose.capsules) {
      lo = lo.cwiseMin(c.a.cwiseMin(c.b) - Eigen::Vector3d::Constant(c.radius));
      hi = hi.cwiseMax(c.a.cwiseMax(c.b) + Eigen::Vector3d::Constant(c.radius));
    }
    const ImplicitFunction phi = [&pose](const Eigen::Vector3d& x) {
      return capsule_union(pose.capsules, kBlend, x);
    };
    MarchingTetrahedraOptions mt;
    mt.relax_iterations = options.relax_iterations;
    double cell = options.cell_size * (1.0 + options.cell_jitter * (2.0 * uniform(grid_rng) - 1.0));
    bool ok = false;
    for (int attempt = 0; attempt < kMeshAttempts && !ok; ++attempt, cell *= kRefine) {
      const Eigen::Vector3d shift(uniform(grid_rng), uniform(grid_rng), uniform(grid_rng));
      const IsoSurface surface = marching_tetrahedra(phi, iso_grid_around(lo, hi, cell, 2, shift), mt);
      if (surface.F.rows() == 0) continue;
      Mesh mesh(surface.V, surface.F);
      if (!closed_genus_zero(mesh)) {
        reporter.debug("synth: pose " + std::to_string(k) + " meshed with cell " + format("%.4f", cell) +
                       " is not a closed genus-0 manifold (euler characteristic " +
                       std::to_string(mesh.report().euler_characteristic) + ", " +
                       std::to_string(mesh.report().components) + " component(s)); refining the grid");
        continue;
      }
      // Only relaxation can fold a face over; the raw extraction is oriented by construction (its slivers may
      // disagree with grad phi numerically, which is no fold).
      if (const int inverted = mt.relax_iterations > 0 ? inverted_faces(mesh, phi, cell) : 0; inverted > 0) {
        reporter.debug("synth: pose " + std::to_string(k) + " meshed with cell " + format("%.4f", cell) +
                       " has " + std::to_string(inverted) + " folded face(s); refining the grid");
        continue;
      }
      ok = true;
      pose.mesh = std::move(mesh);
      pose.cell_size = cell;
    }
    if (!ok)
      throw SolverFailure("synthetic_figure: pose " + std::to_string(k) +
                          " could not be meshed as a closed genus-0 manifold; use a smaller cell_size");

    const Eigen::Vector3d nose = pose.tips.row(0).transpose();
    (pose.mesh.V().rowwise() - nose.transpose()).rowwise().squaredNorm().minCoeff(&pose.source_vertex);

    reporter.info("synth: pose " + std::to_string(k + 1) + "/" + std::to_string(options.num_poses) + ": " +
                  std::to_string(pose.mesh.num_vertices()) + " vertices, " +
                  std::to_string(pose.mesh.num_faces()) + " faces, cell " + format("%.4f", pose.cell_size) +
                  ", min angle " + format("%.1f deg", min_angle_degrees(pose.mesh.V(), pose.mesh.F())));
    figure.poses.push_back(std::move(pose));
    reporter.progress("synth", (k + 1) / static_cast<double>(options.num_poses));
  }
  return figure;
}

void write_synthetic_figure(const std::string& directory, const SyntheticFigure& figure) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw IoError("write_synthetic_figure: cannot create directory '" + directory + "'" +
                  (ec ? ": " + ec.message() : std::string()));

  nlohmann::json poses = nlohmann::json::array();
  for (std::size_t k = 0; k < figure.poses.size(); ++k) {
    const SyntheticPose& pose = figure.poses[k];
    char name[32];
    std::snprintf(name, sizeof name, "pose_%02zu.obj", k);
    // Written here rather than through hskel::write_mesh to keep the synthetic data independent of the io
    // module; the format is the plain OBJ subset every reader accepts.
    const std::string path = (fs::path(directory) / name).string();
    std::FILE* file = std::fopen(path.c_str(), "w");
    if (!file) throw IoError("write_synthetic_figure: cannot open '" + path + "' for writing");
    const Eigen::MatrixX3d& V = pose.mesh.V();
    const Eigen::MatrixX3i& F = pose.mesh.F();
    std::fprintf(file, "# hskel synthetic figure, pose %zu\n", k);
    for (Eigen::Index v = 0; v < V.rows(); ++v)
      std::fprintf(file, "v %.17g %.17g %.17g\n", V(v, 0), V(v, 1), V(v, 2));
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      std::fprintf(file, "f %d %d %d\n", F(f, 0) + 1, F(f, 1) + 1, F(f, 2) + 1);
    const bool failed = std::ferror(file) != 0;
    if (std::fclose(file) != 0 || failed)
      throw IoError("write_synthetic_figure: error while writing '" + path + "'");
    poses.push_back({{"file", name},
                     {"source_vertex", pose.source_vertex},
                     {"vertices", pose.mesh.num_vertices()},
                     {"faces", pose.mesh.num_faces()},
                     {"cell_size", pose.cell_size}});
  }

  auto positions = [&](auto row_of) {
    nlohmann::json list = nlohmann::json::array();
    for (const SyntheticPose& pose : figure.poses) {
      const Eigen::Vector3d x = row_of(pose);
      list.push_back({x.x(), x.y(), x.z()});
    }
    return list;
  };
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t j = 0; j < figure.joint_names.size(); ++j) {
    const int parent = figure.parents[j];
    joints.push_back(
        {{"name", figure.joint_names[j]},
         {"parent", parent},
         {"parent_name", parent < 0 ? std::string() : figure.joint_names[static_cast<std::size_t>(parent)]},
         {"positions", positions([&](const SyntheticPose& p) {
            return Eigen::Vector3d(p.joints.row(static_cast<Eigen::Index>(j)).transpose());
          })}});
  }
  nlohmann::json tips = nlohmann::json::array();
  for (std::size_t t = 0; t < figure.tip_names.size(); ++t) {
    nlohmann::json tip = {{"name", figure.tip_names[t]},
                          {"positions", positions([&](const SyntheticPose& p) {
                             return Eigen::Vector3d(p.tips.row(static_cast<Eigen::Index>(t)).transpose());
                           })}};
    tip["ends"] = positions([&](const SyntheticPose& p) {
      return Eigen::Vector3d(p.ends.row(static_cast<Eigen::Index>(t)).transpose());
    });
    if (t < figure.tip_joints.size()) tip["joint"] = figure.tip_joints[t];
    tips.push_back(tip);
  }
  const nlohmann::json truth = {{"format", "hskel-synthetic-truth"},
                                {"version", 1},
                                {"joints", joints},
                                {"tips", tips},
                                {"poses", poses}};

  const std::string path = (fs::path(directory) / "skeleton_truth.json").string();
  std::ofstream out(path);
  if (!out) throw IoError("write_synthetic_figure: cannot open '" + path + "' for writing");
  out << truth.dump(2) << '\n';
  out.close();
  if (!out) throw IoError("write_synthetic_figure: error while writing '" + path + "'");
}

}  // namespace hskel
