// Reading triangle meshes from files: OBJ, PLY (ascii and binary), OFF, STL (ascii and binary), glTF/GLB,
// FBX, DAE. Every reader ends in the same clean-up (clean_mesh.h), each step a documented repair logged as a
// warning:
//   1. polygons are triangulated (as a fan from their first vertex);
//   2. vertices at the same position (within weld_tolerance x bbox diagonal) are welded, because
//      per-corner attributes (OBJ `vn`/`vt` indices, glTF triangle soups) must not split the surface;
//   3. faces that became degenerate (a repeated vertex, or zero area) and duplicate faces are dropped;
//   4. unreferenced vertices are dropped.
// The remaining problems (boundary loops, non-manifold edges, several components) are reported through
// the reporter as warnings and kept in Mesh::report(): they are properties of the data, not repaired.
//
// Readers: OBJ, PLY, OFF and STL are parsed here in double precision, keeping the file's vertex order
// (Assimp 5.2 reads in single precision, splits OBJ/PLY vertices per face corner and crashes on truncated
// PLY files). .gltf/.glb go through tinygltf (the default scene's mesh nodes with their world transforms;
// skinned meshes in their stored bind pose, as the glTF spec requires); if the program's tinygltf symbols
// are shadowed by libdraco's incompatible bundled copy (a link-order problem), through Assimp instead,
// with a warning. .fbx/.dae go through Assimp (all meshes, node transforms applied).
// Vertex numbers in error messages count from 0 in file order (for STL and unindexed glTF, corners).
#pragma once

#include <string>

#include "hskel/core/reporter.h"
#include "hskel/io/clean_mesh.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

// Reads the mesh in `path`; the format is chosen by the file extension (case-insensitive).
// Throws IoError (naming the file and the problem) when the file is missing, empty, truncated, not of its
// format, holds no triangles, or has non-finite coordinates; InvalidInput when the options are invalid.
Mesh read_mesh(const std::string& path, const ReadMeshOptions& options = {},
               const Reporter& reporter = silent_reporter());

}  // namespace hskel
