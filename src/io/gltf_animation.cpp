// Skinned glTF reading and posing (gltf_animation.h). Accessor access follows read_gltf.cpp: every accessor
// is bounds-checked here rather than trusted from the parsed model. Those helpers are private to
// read_gltf.cpp, so the two needed here are repeated (kept identical in behaviour).
#include "hskel/io/gltf_animation.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "hskel/core/error.h"
#include "hskel/io/write_mesh.h"
#include "gltf_accessors.h"
#include "mesh_readers.h"

namespace hskel {
namespace {

using io_detail::fail;

using io_detail::AccessorView;
using io_detail::read_component;
using io_detail::view_accessor;

// All elements of an accessor as a count x components matrix.
Eigen::MatrixXd read_all(const tinygltf::Model& model, int index, int components, const std::string& what) {
  const AccessorView v = view_accessor(model, index, what);
  if (v.components != components)
    fail(what + " has " + std::to_string(v.components) + " components per element, expected " +
         std::to_string(components));
  Eigen::MatrixXd out(static_cast<Eigen::Index>(v.count), components);
  for (size_t e = 0; e < v.count; ++e)
    for (int c = 0; c < components; ++c) out(static_cast<Eigen::Index>(e), c) = read_component(v, e, c);
  if (!out.allFinite()) fail(what + " holds non-finite values");
  return out;
}

Eigen::Matrix4d trs(const Eigen::Vector3d& t, const Eigen::Quaterniond& r, const Eigen::Vector3d& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r.normalized().toRotationMatrix() * s.asDiagonal();
  m.topRightCorner<3, 1>() = t;
  return m;
}

GltfNode read_node(const tinygltf::Node& node) {
  GltfNode n;
  n.name = node.name;
  if (node.matrix.size() == 16) {
    n.has_matrix = true;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) n.matrix(r, c) = node.matrix[4 * c + r];  // column-major in glTF
    return n;
  }
  if (node.translation.size() == 3)
    n.translation = {node.translation[0], node.translation[1], node.translation[2]};
  if (node.rotation.size() == 4)
    n.rotation = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])
                     .normalized();
  if (node.scale.size() == 3) n.scale = {node.scale[0], node.scale[1], node.scale[2]};
  return n;
}

Eigen::Quaterniond quat_row(const Eigen::MatrixXd& values, Eigen::Index row) {
  return Eigen::Quaterniond(values(row, 3), values(row, 0), values(row, 1), values(row, 2));
}

// Value of a channel at time t: a 3-vector (translation, scale) or a quaternion as (x, y, z, w).
Eigen::VectorXd sample_channel(const GltfChannel& ch, double t) {
  const auto& T = ch.times;
  const int K = static_cast<int>(T.size());
  const bool cubic = ch.interpolation == GltfInterpolation::cubic_spline;
  auto value = [&](int k) -> Eigen::VectorXd { return ch.values.row(cubic ? 3 * k + 1 : k).transpose(); };
  if (K == 1 || t <= T.front()) return value(0);
  if (t >= T.back()) return value(K - 1);
  const int k =
      static_cast<int>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;  // T[k] <= t < T[k+1]
  const double dt = T[k + 1] - T[k];
  const double s = dt > 0.0 ? (t - T[k]) / dt : 0.0;
  const bool rotation = ch.path == GltfChannelPath::rotation;
  switch (ch.interpolation) {
    case GltfInterpolation::step:
      return value(k);
    case GltfInterpolation::linear: {
      if (!rotation) return (1.0 - s) * value(k) + s * value(k + 1);
      // Eigen's slerp takes the shorter arc, as the spec asks.
      const Eigen::Quaterniond q =
          quat_row(ch.values, k).normalized().slerp(s, quat_row(ch.values, k + 1).normalized());
      return Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
    }
    case GltfInterpolation::cubic_spline: {
      // Hermite spline (spec appendix C): v_k, out-tangent b_k, in-tangent a_{k+1}, tangents scaled by dt.
      const Eigen::VectorXd v0 = ch.values.row(3 * k + 1).transpose();
      const Eigen::VectorXd b0 = ch.values.row(3 * k + 2).transpose();
      const Eigen::VectorXd a1 = ch.values.row(3 * (k + 1)).transpose();
      const Eigen::VectorXd v1 = ch.values.row(3 * (k + 1) + 1).transpose();
      const double s2 = s * s, s3 = s2 * s;
      Eigen::VectorXd p = (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * dt * b0 + (-2 * s3 + 3 * s2) * v1 +
                          (s3 - s2) * dt * a1;
      if (rotation) p.normalize();
      return p;
    }
  }
  return value(k);
}

std::string available(const GltfSkinnedMesh& s) {
  if (s.animations.empty()) return "the file has no animations";
  std::string list;
  for (const auto& a : s.animations) list += (list.empty() ? "" : ", ") + a;
  return "available: " + list;
}

}  // namespace

GltfSkinnedMesh read_gltf_skin(const std::string& path) {
  try {
    std::string shadow;
    if (!io_detail::tinygltf_is_usable(&shadow))
      fail("tinygltf is shadowed by the incompatible copy in " + shadow + " (link order); cannot read skins");
    const std::string ext = std::filesystem::path(path).extension().string();
    std::string lower = ext;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (!std::filesystem::exists(path)) fail("file not found");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(io_detail::gltf_skip_image, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = lower == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                    : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok)
      fail("not a valid glTF file: " +
           (err.empty() ? std::string("tinygltf could not parse it") : io_detail::printable(err)));

    GltfSkinnedMesh out;
    out.source = path;
    const int num_nodes = static_cast<int>(model.nodes.size());
    out.nodes.resize(num_nodes);
    for (int n = 0; n < num_nodes; ++n) out.nodes[n] = read_node(model.nodes[n]);
    for (int n = 0; n < num_nodes; ++n)
      for (int c : model.nodes[n].children) {
        if (c < 0 || c >= num_nodes) fail("node " + std::to_string(n) + " has a child that does not exist");
        if (out.nodes[c].parent >= 0) fail("node " + std::to_string(c) + " has two parents");
        out.nodes[c].parent = n;
      }
    for (int n = 0; n < num_nodes; ++n) {  // a cycle would make the parent walk endless
      int p = n, steps = 0;
      while (p >= 0 && steps <= num_nodes) p = out.nodes[p].parent, ++steps;
      if (p >= 0) fail("the node graph has a cycle through node " + std::to_string(n));
    }

    // First skinned mesh node with a TRIANGLES primitive.
    int node_index = -1, prim_index = -1;
    for (int n = 0; n < num_nodes && node_index < 0; ++n) {
      const auto& node = model.nodes[n];
      if (node.skin < 0 || node.mesh < 0) continue;
      if (node.mesh >= static_cast<int>(model.meshes.size()) ||
          node.skin >= static_cast<int>(model.skins.size()))
        fail("node " + std::to_string(n) + " refers to a mesh or skin that does not exist");
      const auto& prims = model.meshes[node.mesh].primitives;
      for (size_t p = 0; p < prims.size(); ++p)
        if (prims[p].mode == TINYGLTF_MODE_TRIANGLES) {
          node_index = n, prim_index = static_cast<int>(p);
          break;
        }
    }
    if (node_index < 0) fail("no skinned mesh: the file has no node with a skin and a TRIANGLES primitive");
    const auto& node = model.nodes[node_index];
    const tinygltf::Primitive& prim = model.meshes[node.mesh].primitives[prim_index];
    const std::string what = "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(prim_index);
    auto attribute = [&](const char* name) {
      const auto it = prim.attributes.find(name);
      if (it == prim.attributes.end()) fail(what + " has no " + name + " attribute");
      return it->second;
    };
    out.rest_vertices = read_all(model, attribute("POSITION"), 3, what + " POSITION");
    const Eigen::Index nv = out.rest_vertices.rows();
    const Eigen::MatrixXd J = read_all(model, attribute("JOINTS_0"), 4, what + " JOINTS_0");
    out.weights4 = read_all(model, attribute("WEIGHTS_0"), 4, what + " WEIGHTS_0");
    if (J.rows() != nv || out.weights4.rows() != nv)
      fail(what + ": JOINTS_0 / WEIGHTS_0 do not have one element per vertex");
    out.joints4 = J.cast<int>();

    std::vector<int> corners;
    if (prim.indices >= 0) {
      const Eigen::MatrixXd I = read_all(model, prim.indices, 1, what + " indices");
      corners.resize(I.rows());
      for (Eigen::Index i = 0; i < I.rows(); ++i) {
        if (I(i, 0) < 0 || I(i, 0) >= static_cast<double>(nv))
          fail(what + " index " + std::to_string(static_cast<int64_t>(I(i, 0))) + " is out of range");
        corners[i] = static_cast<int>(I(i, 0));
      }
    } else {
      corners.resize(nv);
      for (Eigen::Index i = 0; i < nv; ++i) corners[i] = static_cast<int>(i);
    }
    const Eigen::Index nf = static_cast<Eigen::Index>(corners.size() / 3);
    if (nf == 0) fail(what + " has no triangles");
    out.faces.resize(nf, 3);
    for (Eigen::Index f = 0; f < nf; ++f)
      for (int c = 0; c < 3; ++c) out.faces(f, c) = corners[3 * f + c];

    const tinygltf::Skin& skin = model.skins[node.skin];
    const int nj = static_cast<int>(skin.joints.size());
    if (nj == 0) fail("skin " + std::to_string(node.skin) + " has no joints");
    std::vector<int> joint_of_node(num_nodes, -1);
    for (int j = 0; j < nj; ++j) {
      const int n = skin.joints[j];
      if (n < 0 || n >= num_nodes)
        fail("skin joint " + std::to_string(j) + " refers to a node that does not exist");
      out.joint_node.push_back(n);
      joint_of_node[n] = j;
      out.joint_names.push_back(model.nodes[n].name.empty() ? "joint_" + std::to_string(j)
                                                            : model.nodes[n].name);
    }
    for (int j = 0; j < nj; ++j) {
      int p = out.nodes[out.joint_node[j]].parent;
      while (p >= 0 && joint_of_node[p] < 0) p = out.nodes[p].parent;
      out.joint_parent.push_back(p >= 0 ? joint_of_node[p] : -1);
    }
    out.inverse_bind.assign(nj, Eigen::Matrix4d::Identity());
    if (skin.inverseBindMatrices >= 0) {
      const Eigen::MatrixXd M = read_all(model, skin.inverseBindMatrices, 16, "skin inverseBindMatrices");
      if (M.rows() < nj) fail("skin inverseBindMatrices has fewer matrices than joints");
      for (int j = 0; j < nj; ++j)
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) out.inverse_bind[j](r, c) = M(j, 4 * c + r);
    }
    for (Eigen::Index v = 0; v < nv; ++v) {
      for (int k = 0; k < 4; ++k)
        if (out.weights4(v, k) != 0.0 && (out.joints4(v, k) < 0 || out.joints4(v, k) >= nj))
          fail(what + " vertex " + std::to_string(v) + " refers to joint " +
               std::to_string(out.joints4(v, k)) + " of a skin with " + std::to_string(nj));
      const double sum = out.weights4.row(v).sum();
      if (!(sum > 0.0)) fail(what + " vertex " + std::to_string(v) + " has no positive skinning weight");
      out.weights4.row(v) /= sum;  // the spec asks for sum 1; quantised weights are off by rounding
    }

    for (size_t a = 0; a < model.animations.size(); ++a) {
      const tinygltf::Animation& anim = model.animations[a];
      GltfAnimation clip;
      clip.name = anim.name.empty() ? "animation_" + std::to_string(a) : anim.name;
      clip.start = std::numeric_limits<double>::infinity();
      clip.end = -std::numeric_limits<double>::infinity();
      for (size_t c = 0; c < anim.channels.size(); ++c) {
        const auto& ch = anim.channels[c];
        const std::string cw = "animation '" + clip.name + "' channel " + std::to_string(c);
        GltfChannel g;
        if (ch.target_path == "translation")
          g.path = GltfChannelPath::translation;
        else if (ch.target_path == "rotation")
          g.path = GltfChannelPath::rotation;
        else if (ch.target_path == "scale")
          g.path = GltfChannelPath::scale;
        else
          continue;  // morph-target weights do not move joints
        if (ch.target_node < 0 || ch.target_node >= num_nodes)
          fail(cw + " targets a node that does not exist");
        if (ch.sampler < 0 || ch.sampler >= static_cast<int>(anim.samplers.size()))
          fail(cw + " refers to a sampler that does not exist");
        g.node = ch.target_node;
        if (out.nodes[g.node].has_matrix)
          fail(cw + " animates node " + std::to_string(g.node) + ", which has a matrix");
        const auto& sampler = anim.samplers[ch.sampler];
        if (sampler.interpolation == "STEP")
          g.interpolation = GltfInterpolation::step;
        else if (sampler.interpolation == "CUBICSPLINE")
          g.interpolation = GltfInterpolation::cubic_spline;
        else if (sampler.interpolation == "LINEAR" || sampler.interpolation.empty())
          g.interpolation = GltfInterpolation::linear;
        else
          fail(cw + " has unknown interpolation '" + io_detail::printable(sampler.interpolation) + "'");
        const Eigen::MatrixXd in = read_all(model, sampler.input, 1, cw + " input");
        g.times.assign(in.data(), in.data() + in.rows());
        if (g.times.empty()) fail(cw + " has no keys");
        for (size_t k = 1; k < g.times.size(); ++k)
          if (!(g.times[k] > g.times[k - 1])) fail(cw + " key times are not increasing");
        const int comps = g.path == GltfChannelPath::rotation ? 4 : 3;
        g.values = read_all(model, sampler.output, comps, cw + " output");
        const size_t per_key = g.interpolation == GltfInterpolation::cubic_spline ? 3 : 1;
        if (static_cast<size_t>(g.values.rows()) != per_key * g.times.size())
          fail(cw + " output has " + std::to_string(g.values.rows()) + " elements for " +
               std::to_string(g.times.size()) + " keys");
        clip.start = std::min(clip.start, g.times.front());
        clip.end = std::max(clip.end, g.times.back());
        clip.channels.push_back(std::move(g));
      }
      if (clip.channels.empty()) clip.start = clip.end = 0.0;
      out.animations.push_back(clip.name);
      out.clips.push_back(std::move(clip));
    }
    return out;
  } catch (const IoError& e) {
    throw IoError(path + ": " + e.what());
  }
}

int find_gltf_animation(const GltfSkinnedMesh& skinned, const std::string& animation_name) {
  for (size_t a = 0; a < skinned.animations.size(); ++a)
    if (skinned.animations[a] == animation_name) return static_cast<int>(a);
  throw IoError(skinned.source + ": no animation named '" + animation_name + "' (" + available(skinned) +
                ")");
}

std::vector<Eigen::Matrix4d> gltf_node_transforms(const GltfSkinnedMesh& skinned, int animation,
                                                  double time) {
  if (animation >= static_cast<int>(skinned.clips.size()))
    throw InvalidInput("animation index " + std::to_string(animation) + " is out of range");
  const int n = static_cast<int>(skinned.nodes.size());
  std::vector<Eigen::Vector3d> T(n), S(n);
  std::vector<Eigen::Quaterniond> R(n);
  for (int i = 0; i < n; ++i)
    T[i] = skinned.nodes[i].translation, R[i] = skinned.nodes[i].rotation, S[i] = skinned.nodes[i].scale;
  if (animation >= 0)
    for (const auto& ch : skinned.clips[animation].channels) {
      const Eigen::VectorXd v = sample_channel(ch, time);
      if (ch.path == GltfChannelPath::translation)
        T[ch.node] = v;
      else if (ch.path == GltfChannelPath::scale)
        S[ch.node] = v;
      else
        R[ch.node] = Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized();
    }
  std::vector<Eigen::Matrix4d> local(n), world(n);
  std::vector<bool> done(n, false);
  for (int i = 0; i < n; ++i)
    local[i] = skinned.nodes[i].has_matrix ? skinned.nodes[i].matrix : trs(T[i], R[i], S[i]);
  // Parents first: resolve each node's chain iteratively (read_gltf_skin rejected cycles).
  for (int i = 0; i < n; ++i) {
    std::vector<int> chain;
    for (int p = i; p >= 0 && !done[p]; p = skinned.nodes[p].parent) chain.push_back(p);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int p = skinned.nodes[*it].parent;
      world[*it] = p >= 0 ? Eigen::Matrix4d(world[p] * local[*it]) : local[*it];
      done[*it] = true;
    }
  }
  return world;
}

PosedFrame pose_gltf_at(const GltfSkinnedMesh& skinned, int animation, double time) {
  const std::vector<Eigen::Matrix4d> world = gltf_node_transforms(skinned, animation, time);
  const int nj = static_cast<int>(skinned.joint_node.size());
  std::vector<Eigen::Matrix4d> skinning(nj);
  PosedFrame f;
  f.time = time;
  f.joint_positions.resize(nj, 3);
  for (int j = 0; j < nj; ++j) {
    const Eigen::Matrix4d& G = world[skinned.joint_node[j]];
    skinning[j] = G * skinned.inverse_bind[j];
    f.joint_positions.row(j) = G.topRightCorner<3, 1>().transpose();
  }
  const Eigen::Index nv = skinned.rest_vertices.rows();
  f.vertices.resize(nv, 3);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const Eigen::Vector4d x(skinned.rest_vertices(v, 0), skinned.rest_vertices(v, 1),
                            skinned.rest_vertices(v, 2), 1.0);
    Eigen::Vector4d y = Eigen::Vector4d::Zero();
    for (int k = 0; k < 4; ++k) {
      const double w = skinned.weights4(v, k);
      if (w != 0.0) y += w * (skinning[skinned.joints4(v, k)] * x);
    }
    f.vertices.row(v) = y.head<3>().transpose();
  }
  return f;
}

std::vector<PosedFrame> pose_gltf_animation(const GltfSkinnedMesh& skinned, const std::string& animation_name,
                                            int frames) {
  if (frames < 1) throw InvalidInput("frames must be at least 1, got " + std::to_string(frames));
  const int a = find_gltf_animation(skinned, animation_name);
  const GltfAnimation& clip = skinned.clips[a];
  std::vector<PosedFrame> out;
  out.reserve(frames);
  for (int k = 0; k < frames; ++k)
    out.push_back(pose_gltf_at(skinned, a, clip.start + (clip.end - clip.start) * k / frames));
  return out;
}

std::vector<PosedFrame> pose_gltf_keys(const GltfSkinnedMesh& skinned, const std::string& animation_name) {
  const int a = find_gltf_animation(skinned, animation_name);
  std::vector<double> times;
  for (const auto& ch : skinned.clips[a].channels) times.insert(times.end(), ch.times.begin(), ch.times.end());
  if (times.empty()) throw InvalidInput(skinned.source + ": animation '" + animation_name + "' has no key");
  std::sort(times.begin(), times.end());
  std::vector<PosedFrame> out;
  for (double t : times)
    if (out.empty() || t - out.back().time > 1e-6) out.push_back(pose_gltf_at(skinned, a, t));
  return out;
}

WeldedSkin weld_gltf_skin(const GltfSkinnedMesh& skinned, const ReadMeshOptions& options,
                          const Reporter& reporter) {
  WeldedSkin w;
  w.mesh = clean_mesh(skinned.rest_vertices, skinned.faces, options, reporter, skinned.source);
  // clean_mesh keeps surviving vertices in order and each keeps the position of the lowest-numbered vertex
  // of its group, so the map is found by one forward scan for exact matches.
  const Eigen::MatrixX3d& V = w.mesh.V();
  const Eigen::Index n = skinned.rest_vertices.rows();
  Eigen::Index i = 0;
  for (Eigen::Index k = 0; k < V.rows(); ++k) {
    while (i < n && skinned.rest_vertices.row(i) != V.row(k)) ++i;
    if (i == n)
      throw InvalidInput(skinned.source + ": the welded vertex " + std::to_string(k) +
                         " has no source vertex");
    w.source_vertex.push_back(static_cast<int>(i++));
  }
  return w;
}

Mesh posed_mesh(const WeldedSkin& welded, const PosedFrame& frame) {
  Eigen::MatrixX3d V(welded.source_vertex.size(), 3);
  for (size_t v = 0; v < welded.source_vertex.size(); ++v) {
    if (welded.source_vertex[v] >= frame.vertices.rows())
      throw InvalidInput("posed_mesh: the frame has fewer vertices than the welded skin refers to");
    V.row(v) = frame.vertices.row(welded.source_vertex[v]);
  }
  return Mesh(V, welded.mesh.F());
}

std::vector<std::string> write_posed_frames(const std::string& dir, const GltfSkinnedMesh& skinned,
                                            const std::string& animation_name,
                                            const std::vector<PosedFrame>& frames, const Reporter& reporter) {
  const WeldedSkin welded = weld_gltf_skin(skinned, {}, reporter);
  const int nj = static_cast<int>(skinned.joint_names.size());
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the directory (" + ec.message() + ")");
  nlohmann::json poses = nlohmann::json::array();
  std::vector<std::string> written;
  for (size_t k = 0; k < frames.size(); ++k) {
    const PosedFrame& f = frames[k];
    if (f.vertices.rows() != skinned.rest_vertices.rows() || f.joint_positions.rows() != nj)
      throw InvalidInput("frame " + std::to_string(k) + " does not belong to " + skinned.source);
    char name[32];
    std::snprintf(name, sizeof name, "pose_%02zu.obj", k);
    const std::string path = (std::filesystem::path(dir) / name).string();
    write_mesh(path, posed_mesh(welded, f));
    written.push_back(path);
    poses.push_back({{"file", name}, {"time", f.time}});
    reporter.progress("write posed frames", static_cast<double>(k + 1) / frames.size());
  }
  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < nj; ++j) {
    nlohmann::json positions = nlohmann::json::array();
    for (const auto& f : frames)
      positions.push_back({f.joint_positions(j, 0), f.joint_positions(j, 1), f.joint_positions(j, 2)});
    joints.push_back(
        {{"name", skinned.joint_names[j]}, {"parent", skinned.joint_parent[j]}, {"positions", positions}});
  }
  const nlohmann::json truth = {
      {"format", "hskel-gltf-truth"}, {"version", 1},     {"source", skinned.source},
      {"animation", animation_name},  {"joints", joints}, {"poses", poses}};
  const std::string jpath = (std::filesystem::path(dir) / "skeleton_truth.json").string();
  std::ofstream out(jpath);
  out << truth.dump(1) << "\n";
  if (!out) throw IoError(jpath + ": cannot write");
  return written;
}

}  // namespace hskel
