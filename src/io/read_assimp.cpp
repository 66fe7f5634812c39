// FBX and COLLADA reader through Assimp: every triangle of every mesh of the scene, with the node transforms
// applied (a mesh instanced by several nodes appears once per node). Only aiProcess_ValidateDataStructure
// and aiProcess_Triangulate run: the validation first, because Assimp's triangulation aborts the process
// on inconsistent faces instead of reporting them; no JoinIdenticalVertices or normal generation, whose
// vertex splitting and merging read_mesh() replaces by its own welding.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>
#include <string>
#include <string_view>

#include "mesh_readers.h"

namespace hskel::io_detail {
namespace {

struct Walker {
  const aiScene* scene;
  RawMesh* out;
  int skipped_faces = 0;

  void walk(const aiNode* node, const aiMatrix4x4& parent, int depth) {
    if (depth > 1000) fail("node hierarchy is deeper than 1000 levels (corrupt file?)");
    const aiMatrix4x4 world = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      if (node->mMeshes[i] >= scene->mNumMeshes) fail("a node refers to a mesh that does not exist");
      add_mesh(scene->mMeshes[node->mMeshes[i]], world);
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) walk(node->mChildren[c], world, depth + 1);
  }

  void add_mesh(const aiMesh* mesh, const aiMatrix4x4& m) {
    const int base = out->num_vertices();
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      // In double: Assimp's single-precision product would add rounding on top of the float storage.
      const double x = p.x, y = p.y, z = p.z;
      out->positions.push_back(m.a1 * x + m.a2 * y + m.a3 * z + m.a4);
      out->positions.push_back(m.b1 * x + m.b2 * y + m.b3 * z + m.b4);
      out->positions.push_back(m.c1 * x + m.c2 * y + m.c3 * z + m.c4);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) {
        ++skipped_faces;
        continue;
      }
      std::vector<int> polygon(face.mNumIndices);
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) fail("a face refers to a vertex that does not exist");
        polygon[k] = base + static_cast<int>(face.mIndices[k]);
      }
      append_fan(polygon.data(), static_cast<int>(polygon.size()), &out->triangles);
    }
  }
};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Assimp 5.2's COLLADA parser loops forever, allocating, on an index list (<p>, <h>) holding anything but
// digits and blanks: it parses a number without advancing. Such lists are rejected before Assimp runs.
void check_collada_index_lists(std::string_view xml) {
  for (const char tag : {'p', 'h'}) {
    const std::string open = std::string("<") + tag, close = std::string("</") + tag + ">";
    for (size_t at = xml.find(open); at != std::string_view::npos; at = xml.find(open, at + 1)) {
      const size_t after = at + open.size();
      if (after >= xml.size() || (xml[after] != '>' && !is_blank(xml[after]))) continue;  // e.g. <param>
      const size_t begin = xml.find('>', after);
      if (begin == std::string_view::npos) return;  // malformed XML: Assimp's parser reports it
      if (xml[begin - 1] == '/') continue;          // an empty element
      const size_t end = xml.find(close, begin);
      if (end == std::string_view::npos) return;
      for (size_t i = begin + 1; i < end; ++i)
        if (!(xml[i] >= '0' && xml[i] <= '9') && !is_blank(xml[i]))
          fail("COLLADA <" + std::string(1, tag) + "> index list holds '" +
               printable(std::string(1, xml[i])) + "' at byte " + std::to_string(i) +
               ", which is not a vertex index (corrupt file)");
    }
  }
}

bool has_dae_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".dae";
}

}  // namespace

RawMesh read_assimp(const std::string& path) {
  if (has_dae_extension(path)) check_collada_index_lists(read_file_bytes(path));
  Assimp::Importer importer;
  // Assimp throws only in rare paths (most errors come back as a null scene); both become IoError.
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate);
  } catch (const std::exception& e) {
    fail("Assimp failed: " + printable(e.what()));
  }
  if (!scene) fail("not a valid file of its format: " + printable(importer.GetErrorString()));
  if (!scene->mRootNode) fail("the scene has no root node");
  // Assimp flags a scene incomplete when part of it could not be read (e.g. a face with a bad index).
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    fail("Assimp could read only part of the file (corrupt or truncated)");
  RawMesh out;
  Walker walker{scene, &out};
  walker.walk(scene->mRootNode, aiMatrix4x4(), 0);
  if (walker.skipped_faces > 0)
    out.notes.push_back("skipped " + std::to_string(walker.skipped_faces) + " point/line primitive(s)");
  return out;
}

}  // namespace hskel::io_detail
