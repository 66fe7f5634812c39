// Posing a skinned, animated glTF 2.0 file (.gltf / .glb) by linear blend skinning, to make ground-truth
// pose sequences with known joints (issue 4, item 1b).
//
// read_gltf_skin() reads the first skinned TRIANGLES primitive (indexed or not; a triangle soup keeps its
// unwelded corners), its skin (joints, inverse bind matrices), the whole node hierarchy (TRS or matrix) and
// every animation's translation / rotation / scale channels. pose_gltf_animation() evaluates the node
// hierarchy at sample times (glTF 2.0 spec 3.11: LINEAR, slerp for rotations, STEP and CUBICSPLINE) and
// skins the rest vertices:
//     v' = sum_i w_i (G_i IBM_i) v
// with G_i the world transform of joint i and IBM_i its inverse bind matrix. As the spec requires
// (3.7.3.3), the transform of the skinned mesh's own node is ignored. Joint positions are the translations
// of the G_i.
//
// write_posed_frames() welds the rest mesh once with clean_mesh() and applies the same vertex map to every
// frame, so all written poses share one vertex count and order (the posed meshes' ground-truth
// correspondence), then writes DIR/pose_NN.obj and DIR/skeleton_truth.json.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/io/clean_mesh.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

// One node of the glTF node hierarchy with its rest (file) transform.
struct GltfNode {
  std::string name;
  int parent = -1;  // index into GltfSkinnedMesh::nodes, -1 for a root
  // Either a matrix (then not animatable, per the spec) or translation * rotation * scale.
  bool has_matrix = false;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

enum class GltfInterpolation { linear, step, cubic_spline };
enum class GltfChannelPath { translation, rotation, scale };

// One animation channel: keyframes of one property of one node.
struct GltfChannel {
  int node = -1;  // index into GltfSkinnedMesh::nodes
  GltfChannelPath path = GltfChannelPath::translation;
  GltfInterpolation interpolation = GltfInterpolation::linear;
  std::vector<double> times;  // increasing key times, seconds
  // One row per output element: 3 columns (translation, scale) or 4 (rotation as x, y, z, w). For
  // CUBICSPLINE three rows per key: in-tangent, value, out-tangent.
  Eigen::MatrixXd values;
};

struct GltfAnimation {
  std::string name;
  std::vector<GltfChannel> channels;
  double start = 0.0;  // smallest key time over the channels
  double end = 0.0;    // largest key time over the channels
};

struct GltfSkinnedMesh {
  std::string source;  // the file read
  // The skinned primitive in its bind pose, as stored (triangle soups keep their unwelded corners).
  Eigen::MatrixX3d rest_vertices;  // #V by 3
  Eigen::MatrixX3i faces;          // #F by 3 indices into rest_vertices
  Eigen::MatrixXi joints4;         // #V by 4 indices into joint_names (JOINTS_0)
  Eigen::MatrixXd weights4;        // #V by 4 skinning weights (WEIGHTS_0), each row normalised to sum 1
  // The skin's joints, in the skin's order.
  std::vector<std::string> joint_names;  // node name, or "joint_<i>" when the node has none
  std::vector<int> joint_parent;         // nearest ancestor that is a joint (index into joints), -1 for none
  std::vector<int> joint_node;           // index into nodes
  std::vector<Eigen::Matrix4d> inverse_bind;  // identity when the skin has none
  std::vector<std::string> animations;        // names ("animation_<i>" when unnamed), in file order
  std::vector<GltfNode> nodes;                // the whole node hierarchy
  std::vector<GltfAnimation> clips;           // same order as `animations`
};

// One posed frame.
struct PosedFrame {
  double time = 0.0;                 // seconds, in the animation's time line
  Eigen::MatrixX3d vertices;         // #V by 3, same order as GltfSkinnedMesh::rest_vertices
  Eigen::MatrixX3d joint_positions;  // #joints by 3, world positions of the joints
};

// Reads `path` (.gltf or .glb). Throws IoError naming the file when it cannot be read, is not valid glTF,
// has no skinned TRIANGLES mesh primitive (or no JOINTS_0 / WEIGHTS_0), or its accessors are out of range.
GltfSkinnedMesh read_gltf_skin(const std::string& path);

// Index of the named animation in skinned.animations. Throws IoError naming the file and listing the
// available animations when there is none of that name.
int find_gltf_animation(const GltfSkinnedMesh& skinned, const std::string& animation_name);

// World transforms of every node at `time` of animation `animation` (index into skinned.clips; -1 poses
// the rest transforms, no animation applied). Times outside the keys are clamped to the first/last key.
std::vector<Eigen::Matrix4d> gltf_node_transforms(const GltfSkinnedMesh& skinned, int animation, double time);

// The skinned mesh and joints at `time` of animation `animation` (-1: the rest transforms).
PosedFrame pose_gltf_at(const GltfSkinnedMesh& skinned, int animation, double time);

// `frames` poses at evenly spaced times start + k (end - start) / frames, k = 0 .. frames-1, of the named
// animation (the end is left out: for a looping clip it repeats the start). Throws IoError (see
// find_gltf_animation) when the animation does not exist, InvalidInput when frames < 1.
std::vector<PosedFrame> pose_gltf_animation(const GltfSkinnedMesh& skinned, const std::string& animation_name,
                                            int frames);

// One frame at every key time of the named animation (the union of its channels' key times, increasing; times
// closer than 1e-6 s are one), e.g. the poses of a GLB written by write_gltf_rig. Throws IoError as
// find_gltf_animation, InvalidInput when the animation has no key.
std::vector<PosedFrame> pose_gltf_keys(const GltfSkinnedMesh& skinned, const std::string& animation_name);

// The rest mesh welded by clean_mesh() with the map from its vertices to the rest_vertices rows they came
// from (the lowest-numbered corner of each welded group): welded.V() == rest_vertices(source_vertex, :).
struct WeldedSkin {
  Mesh mesh;
  std::vector<int> source_vertex;  // #welded vertices, increasing
};
// Throws InvalidInput when clean_mesh() does (no face survives).
WeldedSkin weld_gltf_skin(const GltfSkinnedMesh& skinned, const ReadMeshOptions& options = {},
                          const Reporter& reporter = silent_reporter());

// A posed frame on the welded rest mesh's connectivity: vertex v at frame.vertices(source_vertex[v]). Throws
// InvalidInput when the frame does not belong to the skin.
Mesh posed_mesh(const WeldedSkin& welded, const PosedFrame& frame);

// Writes DIR/pose_00.obj, pose_01.obj, ... (the frames' vertices through the rest mesh's weld, so every
// file has the same vertex count and order) and DIR/skeleton_truth.json:
//   {"format":"hskel-gltf-truth","version":1,"source":FILE,"animation":NAME,
//    "joints":[{"name","parent","positions":[[x,y,z] per frame]}],"poses":[{"file","time"}]}
// ("file" is the OBJ's name relative to DIR). Creates DIR. Returns the written OBJ paths. Throws IoError
// when a file cannot be written, InvalidInput when a frame does not match the skinned mesh.
std::vector<std::string> write_posed_frames(const std::string& dir, const GltfSkinnedMesh& skinned,
                                            const std::string& animation_name,
                                            const std::vector<PosedFrame>& frames,
                                            const Reporter& reporter = silent_reporter());

}  // namespace hskel
