#include "hskel/io/write_rig.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hskel/core/error.h"
#include "hskel/io/write_mesh.h"
#include "hskel/rig/linear_blend_skinning.h"

namespace hskel {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& p) { return json::array({p.x(), p.y(), p.z()}); }
json quat(const Eigen::Quaterniond& q) { return json::array({q.w(), q.x(), q.y(), q.z()}); }

std::string indexed(const char* stem, size_t k, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%02zu.%s", stem, k, ext);
  return name;
}

void save(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.flush();
  if (!out) throw IoError(path.string() + ": cannot write");
}

std::string weights_csv(const SkinWeights& w) {
  std::string s = "vertex,bone,weight\n";
  char line[96];
  for (int v = 0; v < w.num_vertices(); ++v)
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c)
      if (w.influence(v, c) >= 0 && w.weight(v, c) > 0.0) {
        std::snprintf(line, sizeof line, "%d,%d,%.17g\n", v, w.influence(v, c), w.weight(v, c));
        s += line;
      }
  return s;
}

}  // namespace

std::string bone_name(const Rig& rig, int bone) { return rig.skeleton.names[rig.bone_joint[bone]]; }

void write_rig(const std::string& directory, const Rig& rig, const std::vector<const Mesh*>& poses,
               const std::vector<std::string>& files) {
  const size_t N = rig.transforms.size();
  if (poses.size() != N || files.size() != N || rig.correspondence.size() != N || rig.pose_parameters.size() != N)
    throw InvalidInput("write_rig: one mesh, file, correspondence and pose parameter set per pose is needed");
  const std::filesystem::path dir(directory);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(directory + ": cannot create the directory: " + ec.message());
  const Mesh& ref = *poses[rig.reference];
  json j;
  j["format"] = "hskel-rig";
  j["version"] = 1;
  j["poses"] = files;
  j["reference"] = rig.reference;
  j["reference_mesh"] = "reference.obj";
  j["root"] = rig.root;
  json joints = json::array();
  for (int i = 0; i < rig.skeleton.num_joints(); ++i) {
    json pos = json::array();
    for (size_t k = 0; k < N; ++k) pos.push_back(vec(rig.skeleton.joints[k].row(i).transpose()));
    joints.push_back({{"name", rig.skeleton.names[i]}, {"parent", rig.skeleton.parent[i]}, {"positions", pos}});
  }
  j["joints"] = joints;
  json bones = json::array();
  for (size_t b = 0; b < rig.bone_joint.size(); ++b) {
    json T = json::array();
    for (size_t k = 0; k < N; ++k)
      T.push_back({{"rotation", quat(Eigen::Quaterniond(rig.transforms[k][b].R).normalized())},
                   {"translation", vec(rig.transforms[k][b].t)}});
    const int c = rig.bone_joint[b];
    bones.push_back({{"name", bone_name(rig, static_cast<int>(b))},
                     {"joint", c},
                     {"parent_joint", rig.skeleton.parent[c]},
                     {"transforms", T}});
  }
  j["bones"] = bones;
  json params = json::array();
  for (size_t k = 0; k < N; ++k) {
    json per = json::array();
    for (int i : rig.bfs_order) {
      const JointPose& p = rig.pose_parameters[k][i];
      per.push_back({{"joint", i},
                     {"rotation", quat(p.local_rotation)},
                     {"euler_xyz_degrees", vec(p.euler_xyz_degrees)},
                     {"offset_residual", p.offset_residual}});
    }
    params.push_back(per);
  }
  j["pose_parameters"] = params;
  j["weights"] = {{"fitted", "weights_fitted.csv"}, {"heat", "weights_heat.csv"}};
  json per_pose = json::array();
  for (size_t k = 0; k < N; ++k) {
    const Eigen::MatrixX3d skinned = linear_blend_skinning(ref.V(), rig.weights, rig.transforms[k]);
    const double diag = poses[k]->bbox_diagonal();
    const Eigen::VectorXd error = (skinned - rig.correspondence[k].position).rowwise().norm() / diag;
    write_mesh((dir / indexed("reconstructed", k, "obj")).string(), Mesh(skinned, ref.F()));
    write_mesh((dir / indexed("error", k, "ply")).string(), ref, {{"error", error}});
    std::string corr = "vertex,face,b0,b1,b2\n";
    char line[128];
    const SurfacePoints& c = rig.correspondence[k];
    for (Eigen::Index v = 0; v < c.face.size(); ++v) {
      std::snprintf(line, sizeof line, "%ld,%d,%.17g,%.17g,%.17g\n", static_cast<long>(v), c.face[v],
                    c.barycentric(v, 0), c.barycentric(v, 1), c.barycentric(v, 2));
      corr += line;
    }
    save(dir / indexed("correspondence", k, "csv"), corr);
    per_pose.push_back({{"reconstructed", indexed("reconstructed", k, "obj")},
                        {"error", indexed("error", k, "ply")},
                        {"correspondence", indexed("correspondence", k, "csv")},
                        {"identical_connectivity", static_cast<bool>(rig.identical_connectivity[k])},
                        {"rmse", std::sqrt(error.squaredNorm() / std::max<Eigen::Index>(1, error.size()))},
                        {"max_error", error.size() ? error.maxCoeff() : 0.0}});
  }
  j["per_pose"] = per_pose;
  write_mesh((dir / "reference.obj").string(), ref);
  save(dir / "weights_fitted.csv", weights_csv(rig.weights));
  save(dir / "weights_heat.csv", weights_csv(rig.heat_weights));
  save(dir / "rig.json", j.dump(1) + "\n");
}

}  // namespace hskel
