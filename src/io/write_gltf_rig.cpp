#include "hskel/io/write_gltf_rig.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "atomic_file.h"
#include "hskel/core/error.h"
#include "hskel/geometry/vertex_normals.h"
#include "hskel/io/rig_export.h"
#include "mesh_readers.h"

namespace hskel {

bool GltfRigOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(frames_per_second > 0.0 && std::isfinite(frames_per_second)))
    return fail("frames_per_second must be positive");
  if (animation.empty()) return fail("the animation needs a name");
  return true;
}

namespace {

// The model's one buffer, filled view by view; every view starts on a 4-byte boundary (the largest component
// here).
struct BufferBuilder {
  tinygltf::Model& model;

  int view(const void* data, size_t bytes, int target) {
    auto& buf = model.buffers[0].data;
    while (buf.size() % 4) buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model.bufferViews.push_back(v);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  // An accessor on a view of its own; min/max (per component) when given.
  template <typename T>
  int accessor(const std::vector<T>& values, int component_type, int type, int components, int target,
               bool bounds = false) {
    tinygltf::Accessor a;
    a.bufferView = view(values.data(), values.size() * sizeof(T), target);
    a.componentType = component_type;
    a.type = type;
    a.count = values.size() / components;
    if (bounds) {
      a.minValues.assign(components, std::numeric_limits<double>::infinity());
      a.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for (size_t i = 0; i < values.size(); ++i) {
        const int c = static_cast<int>(i % components);
        a.minValues[c] = std::min(a.minValues[c], static_cast<double>(values[i]));
        a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(values[i]));
      }
    }
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }
};

void push3(std::vector<float>& out, const Eigen::Vector3d& v) {
  for (int c = 0; c < 3; ++c) out.push_back(static_cast<float>(v[c]));
}

// A unit quaternion as float x, y, z, w, renormalised in float (the validator checks unit length).
void push_quaternion(std::vector<float>& out, const Eigen::Quaterniond& q) {
  Eigen::Vector4f v(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
                    static_cast<float>(q.w()));
  v.normalize();
  for (int c = 0; c < 4; ++c) out.push_back(v[c]);
}

// Weights of one vertex in float summing to 1 in float: the validator checks the sum of the stored values.
Eigen::Vector4f normalised_weights(const Eigen::Vector4d& w) {
  Eigen::Vector4f f = (w / w.sum()).cast<float>();
  int largest = 0;
  for (int c = 1; c < 4; ++c)
    if (f[c] > f[largest]) largest = c;
  double others = 0.0;
  for (int c = 0; c < 4; ++c)
    if (c != largest) others += f[c];
  f[largest] = static_cast<float>(1.0 - others);
  return f;
}

}  // namespace

void write_gltf_rig(const std::string& path, const Rig& rig, const Mesh& reference,
                    const GltfRigOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("glTF export options: " + why);
  check_exportable_rig(rig, &reference);
  std::string shadow;
  if (!io_detail::tinygltf_is_usable(&shadow))
    throw IoError(path + ": tinygltf is shadowed by the incompatible copy in " + shadow + " (link order)");
  const RigSkeleton& s = rig.skeleton;
  const int J = s.num_joints(), N = s.num_poses();
  if (J > 65535) throw InvalidInput("glTF export: more than 65535 joints");
  const SkinWeights& W = options.heat_weights ? rig.heat_weights : rig.weights;
  const Eigen::MatrixX3d& J0 = s.joints[rig.reference];

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "hskel";
  model.buffers.resize(1);
  BufferBuilder bb{model};

  // The skin's joints: the root first, so that the unused JOINTS_0 slots, which must be 0 with weight 0,
  // point at the root, which carries no weight (no joint is then repeated with a non-zero weight); then in
  // index order.
  std::vector<int> skin_joints{rig.root}, skin_index(J, 0);
  for (int j = 0; j < J; ++j)
    if (j != rig.root) skin_index[j] = static_cast<int>(skin_joints.size()), skin_joints.push_back(j);

  // The mesh: positions, normals, triangles, skin attributes.
  const Eigen::MatrixX3d& V = reference.V();
  const Eigen::MatrixX3d normals = vertex_normals(reference);
  std::vector<float> pos, nrm, wts;
  std::vector<uint16_t> jts;
  std::vector<uint32_t> idx;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    push3(pos, V.row(v).transpose());
    Eigen::Vector3f n = normals.row(v).transpose().cast<float>();
    n = n.norm() > 0.5f ? Eigen::Vector3f(n.normalized())
                        : Eigen::Vector3f(0.f, 0.f, 1.f);  // unreferenced vertex
    for (int c = 0; c < 3; ++c) nrm.push_back(n[c]);
    Eigen::Vector4d w = Eigen::Vector4d::Zero();
    Eigen::Vector4i j = Eigen::Vector4i::Zero();
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c)
      if (W.influence(v, c) >= 0 && W.weight(v, c) > 0.0)
        w[c] = W.weight(v, c), j[c] = skin_index[rig.bone_joint[W.influence(v, c)]];
    const Eigen::Vector4f f = normalised_weights(w);
    for (int c = 0; c < 4; ++c) {
      wts.push_back(w[c] > 0.0 ? f[c] : 0.0f);
      jts.push_back(static_cast<uint16_t>(w[c] > 0.0 ? j[c] : 0));
    }
  }
  const Eigen::MatrixX3i& F = reference.F();
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) idx.push_back(static_cast<uint32_t>(F(f, c)));
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = bb.accessor(pos, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                            TINYGLTF_TARGET_ARRAY_BUFFER, true);
  prim.attributes["NORMAL"] =
      bb.accessor(nrm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["JOINTS_0"] = bb.accessor(jts, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
                                            4, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["WEIGHTS_0"] =
      bb.accessor(wts, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.indices = bb.accessor(idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 1,
                             TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  tinygltf::Mesh mesh;
  mesh.name = "reference";
  mesh.primitives.push_back(prim);
  model.meshes.push_back(mesh);

  // One node per joint (node j is joint j), at its reference position relative to its parent.
  const auto children = s.children();
  for (int j = 0; j < J; ++j) {
    tinygltf::Node n;
    n.name = s.names[j];
    const int p = s.parent[j];
    const Eigen::Vector3d t = p >= 0 ? Eigen::Vector3d(J0.row(j) - J0.row(p)) : Eigen::Vector3d(J0.row(j));
    n.translation = {t.x(), t.y(), t.z()};
    n.children = children[j];
    model.nodes.push_back(n);
  }
  tinygltf::Node mesh_node;
  mesh_node.name = "reference";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  model.nodes.push_back(mesh_node);

  tinygltf::Skin skin;
  skin.name = "rig";
  skin.skeleton = rig.root;
  std::vector<float> ibm;
  for (int j : skin_joints) {
    skin.joints.push_back(j);
    Eigen::Matrix4f M = Eigen::Matrix4f::Identity();
    M.topRightCorner<3, 1>() = -J0.row(j).transpose().cast<float>();
    for (int k = 0; k < 16; ++k) ibm.push_back(M.data()[k]);  // column-major, as glTF stores matrices
  }
  skin.inverseBindMatrices = bb.accessor(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 16, 0);
  model.skins.push_back(skin);

  // The animation: per joint node, its frame relative to its parent's in every pose.
  std::vector<std::vector<RigidTransform>> frames;
  for (int k = 0; k < N; ++k) frames.push_back(joint_frames(rig, k));
  std::vector<float> times;
  for (int k = 0; k < N; ++k) times.push_back(static_cast<float>(k / options.frames_per_second));
  tinygltf::Animation anim;
  anim.name = options.animation;
  const int input = bb.accessor(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1, 0, true);
  for (int j = 0; j < J; ++j) {
    const int p = s.parent[j];
    std::vector<float> tr, rot;
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (int k = 0; k < N; ++k) {
      const RigidTransform& c = frames[k][j];
      const Eigen::Matrix3d Rp = p >= 0 ? frames[k][p].R : Eigen::Matrix3d::Identity();
      const Eigen::Vector3d tp = p >= 0 ? frames[k][p].t : Eigen::Vector3d::Zero();
      push3(tr, Rp.transpose() * (c.t - tp));
      Eigen::Quaterniond q(Rp.transpose() * c.R);
      q.normalize();
      if (q.dot(previous) < 0.0) q.coeffs() *= -1.0;  // the same rotation, on the near side of the last key
      previous = q;
      push_quaternion(rot, q);
    }
    const struct {
      const char* path;
      const std::vector<float>* values;
      int type, components;
    } channels[] = {{"translation", &tr, TINYGLTF_TYPE_VEC3, 3}, {"rotation", &rot, TINYGLTF_TYPE_VEC4, 4}};
    for (const auto& ch : channels) {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = bb.accessor(*ch.values, TINYGLTF_COMPONENT_TYPE_FLOAT, ch.type, ch.components, 0);
      sampler.interpolation = "LINEAR";
      anim.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
      channel.target_node = j;
      channel.target_path = ch.path;
      anim.channels.push_back(channel);
    }
  }
  model.animations.push_back(anim);

  tinygltf::Scene scene;
  scene.name = "rig";
  scene.nodes = {rig.root, J};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw IoError(path + ": tinygltf could not write the GLB");
  io_detail::write_file_atomically(path, out.str());
}

}  // namespace hskel
