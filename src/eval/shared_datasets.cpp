#include "hskel/eval/shared_datasets.h"

#include <algorithm>
#include <filesystem>

#include "hskel/core/error.h"
#include "hskel/eval/ground_truth.h"
#include "hskel/io/gltf_animation.h"
#include "hskel/io/read_mesh.h"
#include "hskel/skeleton/pose_geometry.h"

namespace fs = std::filesystem;

namespace hskel {

std::vector<std::string> shared_dataset_names() {
  return {"horse-16", "horse-gallop", "cat", "lion", "crane", "samba", "wolf", "cow", "cheburashka", "fox-run"};
}

namespace {

const char* kGallop[] = {"0001", "0004", "0007", "0013", "0016", "0019", "0025", "0028", "0031", "0037", "0040", "0043"};

int largest_z_vertex(const Mesh& m) {
  int v = 0;
  m.V().col(2).maxCoeff(&v);
  return v;
}

// Reads the relative paths under `root` as the set's poses.
void read_poses(BenchmarkDataset& d, const fs::path& root, const std::vector<std::string>& relative,
                const Reporter& reporter) {
  for (const auto& r : relative) {
    const fs::path p = root / r;
    d.files.push_back(p.string());
    d.poses.push_back(read_mesh(p.string(), {}, reporter));
  }
}

// hyperspectral-skinning-gt: the rest mesh, then the posed meshes of one poses-N folder; truth = the TGF
// skeleton posed by each pose's .Tmat (SOURCES.md: [J, 1] T_b for a bone b touching joint j).
BenchmarkDataset hyperspectral(const fs::path& data, const std::string& name, const std::string& rest_obj,
                               const std::string& folder, const std::vector<std::string>& pose_stems,
                               const Reporter& reporter) {
  BenchmarkDataset d;
  d.name = name;
  const fs::path root = data / "hyperspectral-skinning-gt" / (name + "-all");
  std::vector<std::string> rel{rest_obj};
  for (const auto& s : pose_stems) rel.push_back(folder + "/" + s + ".obj");
  read_poses(d, root, rel, reporter);
  const Skeleton rest = read_tgf((root / (name + ".tgf")).string());
  d.truth.push_back(rest);
  for (const auto& s : pose_stems) {
    Skeleton t = rest;
    t.joints = posed_joints(rest, read_tmat((root / folder / (s + ".Tmat")).string()));
    d.truth.push_back(t);
  }
  return d;
}

std::vector<std::string> numbered(const std::string& prefix, int first, int last, int width) {
  std::vector<std::string> out;
  for (int i = first; i <= last; ++i) {
    std::string n = std::to_string(i);
    while (static_cast<int>(n.size()) < width) n = "0" + n;
    out.push_back(prefix + n);
  }
  return out;
}

BenchmarkDataset load_one(const fs::path& data, const std::string& name, const Reporter& reporter) {
  BenchmarkDataset d;
  const fs::path sumner = data / "sumner-deftransfer";
  if (name == "horse-16") {
    // The paper's Table 1 setting: 16 poses of ~20k triangles (230 s in 2009). The 11 horse poses and the first
    // 5 gallop frames.
    std::vector<std::string> rel{"horse-poses/horse-poses.obj"};
    for (int i = 1; i <= 10; ++i) rel.push_back("horse-poses/" + std::to_string(i) + ".obj");
    for (int i = 0; i < 5; ++i) rel.push_back(std::string("horse-gallop/") + kGallop[i] + ".obj");
    read_poses(d, sumner, rel, reporter);
    d.remesh_faces = 20000;
    d.paper_seconds = 10 + 119 + 51 + 10 + 40;
  } else if (name == "horse-gallop") {
    std::vector<std::string> rel;
    for (const char* g : kGallop) rel.push_back(std::string("horse-gallop/") + g + ".obj");
    read_poses(d, sumner, rel, reporter);
    // The nose: the rest pose's vertex of largest z (the rest pose faces +z; the gallop frames share its
    // triangulation, checked). The first gallop frame's own largest z is a front hoof reaching forward.
    const Mesh rest = read_mesh((sumner / "horse-poses" / "horse-poses.obj").string(), {}, reporter);
    if (!same_connectivity(rest, d.poses[0]))
      throw InvalidInput("horse-gallop: the gallop frames no longer share the rest pose's triangulation");
    d.source_vertex = largest_z_vertex(rest);
    d.source_note = "nose (vertex of largest z on the rest pose)";
  } else if (name == "cat" || name == "lion") {
    std::vector<std::string> rel{name + "-poses/" + name + "-reference.obj"};
    for (const auto& s : numbered(name + "-poses/" + name + "-", 1, name == "cat" ? 9 : 5, 2)) rel.push_back(s + ".obj");
    read_poses(d, sumner, rel, reporter);
  } else if (name == "crane" || name == "samba") {
    std::vector<std::string> rel;
    for (const auto& frame : {"0000", "0022", "0044", "0066", "0088", "0110", "0132", "0154"})
      rel.push_back(name + "/mesh_" + frame + ".obj");
    read_poses(d, data / "vlasic-mesh-animation", rel, reporter);
  } else if (name == "wolf") {
    d = hyperspectral(data, "wolf", "wolf_clean.obj", "poses-1", numbered("wolf-", 1, 6, 1), reporter);
  } else if (name == "cow") {
    d = hyperspectral(data, "cow", "cow_clean.obj", "poses-1", numbered("cow-", 1, 2, 1), reporter);
  } else if (name == "cheburashka") {
    d = hyperspectral(data, "cheburashka", "cheburashka.obj", "poses-2", numbered("cheburashka-", 1, 11, 2),
                      reporter);
    d.source_vertex = 2873;
    d.source_note = "vertex 2873 (hand-picked, the face)";
  } else if (name == "fox-run") {
    // 8 frames of the Fox's Run animation posed by linear blend skinning; truth = the glTF joints.
    const std::string file = (data / "gltf-rigged" / "Fox.glb").string();
    const GltfSkinnedMesh skinned = read_gltf_skin(file);
    const WeldedSkin welded = weld_gltf_skin(skinned, {}, reporter);
    for (const PosedFrame& f : pose_gltf_animation(skinned, "Run", 8)) {
      d.files.push_back(file + "#Run@" + std::to_string(f.time));
      d.poses.push_back(posed_mesh(welded, f));
      d.truth.push_back(skeleton_from_parents(f.joint_positions, skinned.joint_parent));
    }
    // The Fox is low-poly (576 triangles, ears and paws a few triangles wide); an isotropic remesh at that count
    // cannot follow them, so its remeshed poses are finer (still a triangulation of their own).
    d.remesh_faces = 4000;
  } else {
    std::string known;
    for (const auto& n : shared_dataset_names()) known += (known.empty() ? "" : ", ") + n;
    throw InvalidInput("unknown benchmark data set '" + name + "' (known: " + known + ", synthetic)");
  }
  d.name = name;
  if (name == "horse-16" || name == "cat") {
    // These face +z: the nose is the vertex of largest z.
    d.source_vertex = largest_z_vertex(d.poses[0]);
    d.source_note = "nose (vertex of largest z)";
  }
  if (d.source_note.empty()) d.source_note = "automatic";
  return d;
}

}  // namespace

std::vector<BenchmarkDataset> load_shared_datasets(const std::string& data_dir, const std::vector<std::string>& names,
                                                   const Reporter& reporter) {
  const fs::path data(data_dir);
  const std::vector<std::string> wanted = names.empty() ? shared_dataset_names() : names;
  const bool needs_data = std::any_of(wanted.begin(), wanted.end(), [](const std::string& n) { return n != "synthetic"; });
  if (needs_data && !fs::is_directory(data))
    throw IoError(data_dir + ": no such folder (the shared data: ../shared/data beside the repository)");
  std::vector<BenchmarkDataset> out;
  for (size_t i = 0; i < wanted.size(); ++i) {
    reporter.progress("load data sets", static_cast<double>(i) / static_cast<double>(wanted.size()));
    if (wanted[i] == "synthetic")
      out.push_back(synthetic_dataset({}, reporter));
    else
      out.push_back(load_one(data, wanted[i], reporter));
  }
  reporter.progress("load data sets", 1.0);
  return out;
}

BenchmarkDataset synthetic_dataset(const SyntheticFigureOptions& options, const Reporter& reporter) {
  const SyntheticFigure fig = synthetic_figure(options, reporter);
  BenchmarkDataset d;
  d.name = "synthetic";
  for (size_t k = 0; k < fig.poses.size(); ++k) {
    d.files.push_back("synthetic pose " + std::to_string(k));
    d.poses.push_back(fig.poses[k].mesh);
    // The joints plus the end of every last bone (the head's included), as a rig has end joints.
    const SyntheticPose& p = fig.poses[k];
    Eigen::MatrixX3d points(p.joints.rows() + p.ends.rows(), 3);
    points << p.joints, p.ends;
    std::vector<int> parents = fig.parents;
    parents.insert(parents.end(), fig.tip_joints.begin(), fig.tip_joints.end());
    d.truth.push_back(skeleton_from_parents(points, parents));
  }
  d.source_vertex = fig.poses[0].source_vertex;
  d.source_note = "head tip (known)";
  return d;
}

}  // namespace hskel
