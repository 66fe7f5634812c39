// glTF 2.0 reader (.gltf and .glb) through tinygltf: every triangle primitive (TRIANGLES, TRIANGLE_STRIP,
// TRIANGLE_FAN; indexed or not) of every mesh node of the default scene, with the node's world transform
// applied. Skinned mesh nodes are the exception: the glTF 2.0 spec (3.7.3.3) says their node transform must
// be ignored, so their positions are taken as stored (the bind pose). Every accessor and index is
// bounds-checked here rather than trusted from the parsed model.
#include <dlfcn.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>
#include <string>

#include "gltf_accessors.h"
#include "mesh_readers.h"

namespace hskel::io_detail {

// Image data is not needed: skipping the decoder makes loading faster and keeps texture bugs out.
bool gltf_skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                     void*) {
  return true;
}

AccessorView view_accessor(const tinygltf::Model& model, int index, const std::string& what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    fail(what + " refers to accessor " + std::to_string(index) + ", which does not exist");
  const tinygltf::Accessor& a = model.accessors[index];
  const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
  if (a.sparse.isSparse) fail(name + " is sparse; sparse accessors are not supported");
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size()))
    fail(name +
         " has no valid bufferView (compressed mesh, e.g. KHR_draco_mesh_compression, is not supported)");
  const tinygltf::BufferView& bv = model.bufferViews[a.bufferView];
  if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size()))
    fail(name + ": its bufferView refers to a buffer that does not exist");
  const tinygltf::Buffer& buffer = model.buffers[bv.buffer];
  AccessorView v;
  v.count = a.count;
  v.component_type = a.componentType;
  v.components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  v.normalized = a.normalized;
  const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  if (v.components <= 0 || component_size <= 0) fail(name + " has an invalid type or component type");
  const int stride = a.ByteStride(bv);
  if (stride <= 0) fail(name + " has an invalid byteStride");
  v.stride = static_cast<size_t>(stride);
  const size_t element = static_cast<size_t>(component_size) * static_cast<size_t>(v.components);
  // The last element must end inside both the bufferView and the buffer.
  const long double end = static_cast<long double>(a.byteOffset) +
                          (v.count == 0 ? 0.0L : static_cast<long double>(v.count - 1) * v.stride + element);
  if (bv.byteOffset + bv.byteLength > buffer.data.size() || end > static_cast<long double>(bv.byteLength))
    fail(name + " reaches past the end of its buffer (truncated or corrupt file)");
  v.data = buffer.data.data() + bv.byteOffset + a.byteOffset;
  return v;
}

namespace {
// Component `component` of an element that starts at p, as stored (unaligned, little-endian as glTF requires).
template <class T>
T load(const unsigned char* p, int component) {
  T x;
  std::memcpy(&x, p + sizeof(T) * static_cast<size_t>(component), sizeof(T));
  return x;
}
}  // namespace

double read_component(const AccessorView& v, size_t element, int component) {
  const unsigned char* p = v.data + element * v.stride;
  // Normalised integers map to [0, 1] (unsigned) or [-1, 1] (signed, the most negative value clamped).
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load<float>(p, component);
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return load<double>(p, component);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const int8_t x = load<int8_t>(p, component);
      return v.normalized ? std::max(x / 127.0, -1.0) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const uint8_t x = load<uint8_t>(p, component);
      return v.normalized ? x / 255.0 : x;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const int16_t x = load<int16_t>(p, component);
      return v.normalized ? std::max(x / 32767.0, -1.0) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const uint16_t x = load<uint16_t>(p, component);
      return v.normalized ? x / 65535.0 : x;
    }
    case TINYGLTF_COMPONENT_TYPE_INT:
      return load<int32_t>(p, component);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return load<uint32_t>(p, component);
  }
  return 0.0;
}

namespace {

Eigen::Matrix4d local_transform(const tinygltf::Node& node) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (node.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[4 * c + r];  // column-major in glTF
    return m;
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (node.translation.size() == 3)
    t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)
    t.rotate(Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])
                 .normalized());
  if (node.scale.size() == 3) t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
  return t.matrix();
}

class SceneWalker {
 public:
  SceneWalker(const tinygltf::Model& model, RawMesh* out)
      : model_(model), out_(out), visited_(model.nodes.size(), false) {}

  void walk(int node_index, const Eigen::Matrix4d& parent) {
    if (node_index < 0 || node_index >= static_cast<int>(model_.nodes.size()))
      fail("the scene refers to node " + std::to_string(node_index) + ", which does not exist");
    // glTF nodes form a forest; a second visit means a cycle or a shared child, both invalid.
    if (visited_[node_index])
      fail("node " + std::to_string(node_index) + " is reached twice (cycle in the node graph)");
    visited_[node_index] = true;
    const tinygltf::Node& node = model_.nodes[node_index];
    const Eigen::Matrix4d world = parent * local_transform(node);
    if (node.mesh >= 0) {
      if (node.mesh >= static_cast<int>(model_.meshes.size()))
        fail("node " + std::to_string(node_index) + " refers to mesh " + std::to_string(node.mesh) +
             ", which does not exist");
      add_mesh(node.mesh, node.skin >= 0 ? Eigen::Matrix4d::Identity() : world);
    }
    for (int child : node.children) walk(child, world);
  }

  int skipped_primitives = 0;

 private:
  void add_mesh(int mesh_index, const Eigen::Matrix4d& world) {
    const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string what = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ++skipped_primitives;
        continue;
      }
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) fail(what + " has no POSITION attribute");
      const AccessorView positions = view_accessor(model_, pos->second, what + " POSITION");
      if (positions.components != 3) fail(what + " POSITION is not a VEC3");
      if (positions.count > static_cast<size_t>(INT32_MAX / 2)) fail(what + " has too many vertices");
      const int base = out_->num_vertices();
      for (size_t v = 0; v < positions.count; ++v) {
        const Eigen::Vector4d x(read_component(positions, v, 0), read_component(positions, v, 1),
                                read_component(positions, v, 2), 1.0);
        const Eigen::Vector4d y = world * x;
        out_->positions.insert(out_->positions.end(), {y[0], y[1], y[2]});
      }
      std::vector<int> corners;
      if (prim.indices >= 0) {
        const AccessorView indices = view_accessor(model_, prim.indices, what + " indices");
        if (indices.components != 1 || (indices.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                        indices.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                        indices.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
          fail(what + " indices are not unsigned integer scalars");
        corners.resize(indices.count);
        for (size_t i = 0; i < indices.count; ++i) {
          const double k = read_component(indices, i, 0);
          if (k >= static_cast<double>(positions.count))
            fail(what + " index " + std::to_string(static_cast<int64_t>(k)) + " is out of range (" +
                 std::to_string(positions.count) + " vertices)");
          corners[i] = static_cast<int>(k);
        }
      } else {
        corners.resize(positions.count);
        for (size_t i = 0; i < positions.count; ++i) corners[i] = static_cast<int>(i);
      }
      auto add = [&](int a, int b, int c) {
        out_->triangles.insert(out_->triangles.end(),
                               {base + corners[a], base + corners[b], base + corners[c]});
      };
      const int n = static_cast<int>(corners.size());
      if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
        for (int i = 0; i + 2 < n; i += 3) add(i, i + 1, i + 2);
      } else if (prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // Every other strip triangle is flipped so that all keep the first one's orientation.
        for (int i = 0; i + 2 < n; ++i) (i % 2 == 0) ? add(i, i + 1, i + 2) : add(i + 1, i, i + 2);
      } else {
        for (int i = 1; i + 1 < n; ++i) add(0, i, i + 1);
      }
    }
  }

  const tinygltf::Model& model_;
  RawMesh* out_;
  std::vector<bool> visited_;
};

}  // namespace

bool tinygltf_is_usable(std::string* shadowing_library) {
  // Debian's libdraco exports its own, older copy of tinygltf with a different class layout. When it comes
  // before libtinygltf in the link order, every tinygltf call binds to it and loading is undefined
  // behaviour (measured: "FS callback not set" errors). The address the program resolved for a tinygltf
  // function tells which library won.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&tinygltf::ReadWholeFile), &info) == 0 || info.dli_fname == nullptr)
    return true;
  const std::string library = info.dli_fname;
  Dl_info self{};
  const bool same_object = dladdr(reinterpret_cast<void*>(&gltf_skip_image), &self) != 0 && self.dli_fname &&
                           library == self.dli_fname;  // tinygltf compiled into this program
  if (library.find("tinygltf") != std::string::npos || same_object) return true;
  if (shadowing_library) *shadowing_library = library;
  return false;
}

RawMesh read_gltf(const std::string& path, bool binary) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(gltf_skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok)
    fail("not a valid glTF file: " +
         (err.empty() ? std::string("tinygltf could not parse it") : printable(err)));
  RawMesh out;
  SceneWalker walker(model, &out);
  if (!model.scenes.empty()) {
    const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (s >= static_cast<int>(model.scenes.size()))
      fail("the default scene " + std::to_string(s) + " does not exist");
    for (int n : model.scenes[s].nodes) walker.walk(n, Eigen::Matrix4d::Identity());
  } else {
    // No scene: every root node (a node that is nobody's child) is drawn.
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const auto& node : model.nodes)
      for (int c : node.children)
        if (c >= 0 && c < static_cast<int>(is_child.size())) is_child[c] = true;
    for (size_t n = 0; n < model.nodes.size(); ++n)
      if (!is_child[n]) walker.walk(static_cast<int>(n), Eigen::Matrix4d::Identity());
  }
  if (walker.skipped_primitives > 0)
    out.notes.push_back("skipped " + std::to_string(walker.skipped_primitives) + " point/line primitive(s)");
  return out;
}

}  // namespace hskel::io_detail
