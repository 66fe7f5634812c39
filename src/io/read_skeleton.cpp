#include "hskel/io/read_skeleton.h"

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>

#include "extract_options_json.h"
#include "hskel/core/error.h"
#include "json_fields.h"

namespace hskel {
namespace {

using io_detail::JsonPlace;
using io_detail::member;
using io_detail::optional_member;
using io_detail::read;
using io_detail::read_member;
using nlohmann::json;

// `v` as the value of `values` whose to_string() it is.
template <class E>
E read_name(const json& v, const JsonPlace& place, std::initializer_list<E> values) {
  std::string s;
  read(v, place, s);
  for (E e : values)
    if (s == to_string(e)) return e;
  place.fail("unknown value '" + s + "'");
}

// A position [x, y, z].
Eigen::RowVector3d read_point(const json& v, const JsonPlace& place) {
  const json& a = io_detail::array(v, place, 3);
  Eigen::RowVector3d p;
  for (int c = 0; c < 3; ++c) read(a[c], place[c], p[c]);
  return p;
}

// Joint i's positions (`key`, one per pose) into row i of every pose's matrix.
void read_positions(const json& joint, const JsonPlace& place, const std::string& key, size_t i,
                    std::vector<Eigen::MatrixX3d>& per_pose) {
  const json& a = io_detail::array(member(joint, place, key), place / key);
  if (a.size() != per_pose.size())
    (place / key)
        .fail(std::to_string(a.size()) + " positions for " + std::to_string(per_pose.size()) + " poses");
  for (size_t k = 0; k < a.size(); ++k) per_pose[k].row(i) = read_point(a[k], (place / key)[k]);
}

void read_joints(const json& j, const JsonPlace& root, SkeletonFile& s) {
  const JsonPlace place = root / "joints";
  const json& joints = io_detail::array(member(j, root, "joints"), place);
  const size_t J = joints.size(), N = s.poses.size();
  s.joints.resize(J);
  s.positions.assign(N, Eigen::MatrixX3d(J, 3));
  const bool initial = J > 0 && optional_member(joints[0], place[0], "initial_positions");
  if (initial) s.initial_positions.assign(N, Eigen::MatrixX3d(J, 3));
  for (size_t i = 0; i < J; ++i) {
    const json& ji = joints[i];
    const JsonPlace at = place[i];
    ExtractedJoint& joint = s.joints[i];
    read_member(ji, at, "name", joint.name);
    read_member(ji, at, "parent", joint.parent);
    if (joint.parent < -1 || joint.parent >= static_cast<int>(J) || joint.parent == static_cast<int>(i))
      (at / "parent")
          .fail(std::to_string(joint.parent) + " is not another joint's index (0 to " +
                std::to_string(J - 1) + ") or -1");
    if (const json* kind = optional_member(ji, at, "kind"))
      joint.kind = read_name(*kind, at / "kind",
                             {JointKind::root, JointKind::junction, JointKind::joint, JointKind::tip});
    if (const json* branch = optional_member(ji, at, "branch")) read(*branch, at / "branch", joint.branch);
    if (const json* isovalue = optional_member(ji, at, "isovalue"))
      read(*isovalue, at / "isovalue", joint.isovalue);
    read_positions(ji, at, "positions", i, s.positions);
    if (initial)
      read_positions(ji, at, "initial_positions", i, s.initial_positions);
    else if (optional_member(ji, at, "initial_positions"))
      (at / "initial_positions").fail("present here but not on joint 0: every joint has them or none");
  }
  // Parents in range (checked above) form a forest unless some walk up from a joint comes back to it: a walk
  // of more than J steps has.
  for (size_t i = 0; i < J; ++i) {
    int p = s.joints[i].parent;
    for (size_t steps = 0; p >= 0; ++steps, p = s.joints[p].parent)
      if (steps > J) (place[i] / "parent").fail("the parents of this joint form a cycle");
  }
}

void read_bones(const json& j, const JsonPlace& root, SkeletonFile& s) {
  const json* bones = optional_member(j, root, "bones");
  if (!bones) return;
  const JsonPlace place = root / "bones";
  io_detail::array(*bones, place);
  const int J = static_cast<int>(s.joints.size());
  s.bone_length = Eigen::VectorXd::Zero(J);
  std::vector<bool> seen(J, false);
  for (size_t b = 0; b < bones->size(); ++b) {
    const JsonPlace at = place[b];
    int parent = -1, child = -1;
    read_member((*bones)[b], at, "parent", parent);
    read_member((*bones)[b], at, "child", child);
    if (child < 0 || child >= J) (at / "child").fail(std::to_string(child) + " is not a joint index");
    if (s.joints[child].parent != parent)
      (at / "parent")
          .fail(std::to_string(parent) + " is not the parent of joint " + std::to_string(child) + " (" +
                std::to_string(s.joints[child].parent) + ")");
    if (seen[child]) (at / "child").fail("joint " + std::to_string(child) + " has two bones");
    seen[child] = true;
    read_member((*bones)[b], at, "length", s.bone_length[child]);
  }
  for (int i = 0; i < J; ++i)
    if (s.joints[i].parent >= 0 && !seen[i]) place.fail("no bone to joint " + std::to_string(i));
}

void read_sources(const json& j, const JsonPlace& root, SkeletonFile& s) {
  const json* source = optional_member(j, root, "source");
  if (!source) return;
  const JsonPlace place = root / "source";
  if (const json* why = optional_member(*source, place, "automatic"))
    read(*why, place / "automatic", s.source_choice);
  const JsonPlace per_pose = place / "per_pose";
  const json& a =
      io_detail::array(member(*source, place, "per_pose"), per_pose, static_cast<long>(s.poses.size()));
  for (size_t k = 0; k < a.size(); ++k) {
    SkeletonFile::PoseSource p;
    read_member(a[k], per_pose[k], "vertex", p.vertex);
    p.method = read_name(member(a[k], per_pose[k], "method"), per_pose[k] / "method",
                         {SourceMethod::given, SourceMethod::automatic, SourceMethod::identical_connectivity,
                          SourceMethod::descriptor, SourceMethod::descriptor_other_side,
                          SourceMethod::descriptor_mapped_again});
    read_member(a[k], per_pose[k], "descriptor_error", p.descriptor_error);
    s.sources.push_back(p);
  }
}

}  // namespace

SkeletonFile read_skeleton_json(const std::string& path_or_dir) {
  std::filesystem::path path(path_or_dir);
  if (std::filesystem::is_directory(path)) path /= "skeleton.json";
  SkeletonFile s;
  s.path = path.string();
  std::ifstream in(path);
  if (!in) throw IoError(s.path + ": cannot open");
  json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw IoError(s.path + ": not valid JSON (" + e.what() + ")");
  }
  const JsonPlace root(s.path);
  std::string format;
  read_member(j, root, "format", format);
  if (format != "hskel-skeleton") (root / "format").fail("'" + format + "', not 'hskel-skeleton'");
  read_member(j, root, "version", s.version);
  if (s.version != 1) (root / "version").fail(std::to_string(s.version) + ": this reader reads version 1");
  read_member(j, root, "poses", s.poses);
  if (s.poses.empty()) (root / "poses").fail("no pose");
  if (const json* reference = optional_member(j, root, "reference"))
    read(*reference, root / "reference", s.reference);
  if (s.reference < 0 || s.reference >= static_cast<int>(s.poses.size()))
    (root / "reference").fail(std::to_string(s.reference) + " is not a pose index");
  if (const json* peer = optional_member(j, root, "peer")) read(*peer, root / "peer", s.peer);
  read_joints(j, root, s);
  read_bones(j, root, s);
  read_sources(j, root, s);
  if (const json* timings = optional_member(j, root, "timings")) {
    if (!timings->is_object())
      (root / "timings").fail(std::string("expected an object, got ") + timings->type_name());
    for (auto it = timings->begin(); it != timings->end(); ++it) {
      double seconds = 0.0;
      read(it.value(), root / "timings" / it.key(), seconds);
      s.timings.emplace_back(it.key(), seconds);
    }
  }
  if (const json* options = optional_member(j, root, "options")) {
    const bool ungrouped = options->is_object() && options->contains("levels") && !options->contains("reeb");
    if (!ungrouped) s.options = io_detail::read_extract_options(*options, root / "options");
  }
  return s;
}

}  // namespace hskel
