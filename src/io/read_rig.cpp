#include "hskel/io/read_rig.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"
#include "hskel/rig/reroot_skeleton.h"

namespace hskel {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw IoError(file + ": " + what); }

const json& at(const json& j, const char* key, const std::string& file) {
  if (!j.is_object() || !j.contains(key)) fail(file, std::string("missing field '") + key + "'");
  return j.at(key);
}

Eigen::Vector3d vec3(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_array() || j.size() != 3) fail(file, field + " is not [x, y, z]");
  Eigen::Vector3d v;
  for (int c = 0; c < 3; ++c) {
    if (!j[c].is_number()) fail(file, field + " is not [x, y, z]");
    v[c] = j[c].get<double>();
  }
  return v;
}

Eigen::Quaterniond quat(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_array() || j.size() != 4) fail(file, field + " is not [w, x, y, z]");
  for (const auto& x : j)
    if (!x.is_number()) fail(file, field + " is not [w, x, y, z]");
  Eigen::Quaterniond q(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>());
  if (!(q.norm() > 0.5 && q.norm() < 2.0)) fail(file, field + " is not a unit quaternion");
  return q.normalized();
}

SkinWeights read_weights(const std::filesystem::path& path, int vertices, int bones) {
  std::ifstream in(path);
  if (!in) fail(path.string(), "cannot open");
  SkinWeights w;
  w.influence.setConstant(vertices, SkinWeights::kMaxInfluences, -1);
  w.weight.setZero(vertices, SkinWeights::kMaxInfluences);
  std::vector<int> filled(vertices, 0);
  std::string line;
  std::getline(in, line);
  if (line.rfind("vertex,bone,weight", 0) != 0) fail(path.string(), "the header is not 'vertex,bone,weight'");
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::istringstream s(line);
    int v = -1, b = -1;
    double x = 0.0;
    char c1 = 0, c2 = 0;
    if (!(s >> v >> c1 >> b >> c2 >> x) || c1 != ',' || c2 != ',')
      fail(path.string(), "line " + std::to_string(n) + " is not vertex,bone,weight");
    if (v < 0 || v >= vertices || b < 0 || b >= bones || !(x >= 0.0 && x <= 1.0 + 1e-9))
      fail(path.string(), "line " + std::to_string(n) + ": vertex, bone or weight out of range");
    if (filled[v] == SkinWeights::kMaxInfluences)
      fail(path.string(), "line " + std::to_string(n) + ": more than 4 weights for vertex " + std::to_string(v));
    w.influence(v, filled[v]) = b, w.weight(v, filled[v]) = x, ++filled[v];
  }
  for (int v = 0; v < vertices; ++v)
    if (filled[v] == 0) fail(path.string(), "vertex " + std::to_string(v) + " has no weight");
  return w;
}

RigFile parse_rig(const json& j, const std::string& file, const std::filesystem::path& dir,
                  const std::string& directory);

}  // namespace

RigFile read_rig(const std::string& directory) {
  const std::filesystem::path dir(directory);
  const std::string file = (dir / "rig.json").string();
  std::ifstream in(file);
  if (!in) fail(file, "cannot open (is it a directory written by hskel rig?)");
  json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    fail(file, std::string("not valid JSON (") + e.what() + ")");
  }
  try {
    return parse_rig(j, file, dir, directory);
  } catch (const json::exception& e) {
    fail(file, std::string("a field has the wrong type (") + e.what() + ")");
  }
}

namespace {

RigFile parse_rig(const json& j, const std::string& file, const std::filesystem::path& dir,
                  const std::string& directory) {
  if (!j.is_object() || j.value("format", "") != "hskel-rig") fail(file, "not an hskel rig.json");
  if (j.value("version", 0) != 1) fail(file, "version " + std::to_string(j.value("version", 0)) + " is not 1");
  RigFile out;
  out.directory = directory;
  Rig& rig = out.rig;
  const json& poses = at(j, "poses", file);
  if (!poses.is_array() || poses.empty()) fail(file, "'poses' is not a non-empty array");
  for (const auto& p : poses) {
    if (!p.is_string()) fail(file, "'poses' holds a non-string");
    out.poses.push_back(p.get<std::string>());
  }
  const int N = static_cast<int>(out.poses.size());
  rig.reference = at(j, "reference", file).get<int>();
  if (rig.reference < 0 || rig.reference >= N) fail(file, "'reference' is out of range");
  const json& joints = at(j, "joints", file);
  if (!joints.is_array() || joints.empty()) fail(file, "'joints' is not a non-empty array");
  const int J = static_cast<int>(joints.size());
  rig.skeleton.joints.assign(N, Eigen::MatrixX3d(J, 3));
  for (int i = 0; i < J; ++i) {
    const std::string f = "joints[" + std::to_string(i) + "]";
    rig.skeleton.names.push_back(at(joints[i], "name", file).get<std::string>());
    const int parent = at(joints[i], "parent", file).get<int>();
    if (parent < -1 || parent >= J || parent == i) fail(file, f + ".parent is out of range");
    rig.skeleton.parent.push_back(parent);
    const json& pos = at(joints[i], "positions", file);
    if (!pos.is_array() || static_cast<int>(pos.size()) != N) fail(file, f + ".positions needs one point per pose");
    for (int k = 0; k < N; ++k) rig.skeleton.joints[k].row(i) = vec3(pos[k], file, f + ".positions").transpose();
  }
  rig.root = at(j, "root", file).get<int>();
  if (rig.root < 0 || rig.root >= J || rig.skeleton.parent[rig.root] != -1) fail(file, "'root' is not the root joint");
  rig.bfs_order = breadth_first_order(rig.skeleton);
  if (static_cast<int>(rig.bfs_order.size()) != J) fail(file, "the joints' parents do not form one tree");
  const json& bones = at(j, "bones", file);
  if (!bones.is_array() || static_cast<int>(bones.size()) != J - 1) fail(file, "'bones' needs one bone per non-root joint");
  rig.transforms.assign(N, std::vector<RigidTransform>(bones.size()));
  for (size_t b = 0; b < bones.size(); ++b) {
    const std::string f = "bones[" + std::to_string(b) + "]";
    const int c = at(bones[b], "joint", file).get<int>();
    if (c < 0 || c >= J || rig.skeleton.parent[c] < 0) fail(file, f + ".joint is not a bone's end");
    rig.bone_joint.push_back(c);
    const json& T = at(bones[b], "transforms", file);
    if (!T.is_array() || static_cast<int>(T.size()) != N) fail(file, f + ".transforms needs one per pose");
    for (int k = 0; k < N; ++k) {
      rig.transforms[k][b].R = quat(at(T[k], "rotation", file), file, f + ".rotation").toRotationMatrix();
      rig.transforms[k][b].t = vec3(at(T[k], "translation", file), file, f + ".translation");
    }
  }
  const json& params = at(j, "pose_parameters", file);
  if (!params.is_array() || static_cast<int>(params.size()) != N) fail(file, "'pose_parameters' needs one set per pose");
  rig.pose_parameters.assign(N, std::vector<JointPose>(J));
  for (int k = 0; k < N; ++k)
    for (const auto& p : params[k]) {
      const int i = at(p, "joint", file).get<int>();
      if (i < 0 || i >= J) fail(file, "pose_parameters: a joint is out of range");
      JointPose& jp = rig.pose_parameters[k][i];
      jp.local_rotation = quat(at(p, "rotation", file), file, "pose_parameters.rotation");
      jp.euler_xyz_degrees = vec3(at(p, "euler_xyz_degrees", file), file, "pose_parameters.euler_xyz_degrees");
      jp.offset_residual = at(p, "offset_residual", file).get<double>();
    }
  const std::string mesh_name = at(j, "reference_mesh", file).get<std::string>();
  try {
    out.reference = read_mesh((dir / mesh_name).string());
  } catch (const Error& e) {
    fail((dir / mesh_name).string(), e.what());
  }
  const json& weights = at(j, "weights", file);
  rig.weights = read_weights(dir / at(weights, "fitted", file).get<std::string>(), out.reference.num_vertices(),
                             static_cast<int>(rig.bone_joint.size()));
  rig.heat_weights = read_weights(dir / at(weights, "heat", file).get<std::string>(), out.reference.num_vertices(),
                                  static_cast<int>(rig.bone_joint.size()));
  for (int k = 0; k < N; ++k) rig.identical_connectivity.push_back(false);
  if (j.contains("per_pose") && j["per_pose"].is_array() && static_cast<int>(j["per_pose"].size()) == N)
    for (int k = 0; k < N; ++k) rig.identical_connectivity[k] = j["per_pose"][k].value("identical_connectivity", false);
  return out;
}

}  // namespace
}  // namespace hskel
