// Reading triangle meshes from files: OBJ, PLY (ascii and binary), OFF, STL, glTF/GLB, FBX, DAE.
// Every reader ends in the same clean-up, each step a documented repair logged as a warning:
//   1. polygons are triangulated;
//   2. vertices at the same position (within weld_tolerance x bbox diagonal) are welded, because
//      per-corner attributes (OBJ `vn`/`vt` indices, glTF triangle soups) must not split the surface;
//   3. faces that became degenerate (a repeated vertex, or zero area) and duplicate faces are dropped;
//   4. unreferenced vertices are dropped.
// The remaining problems (boundary loops, non-manifold edges, several components) are reported through
// the reporter as warnings and kept in Mesh::report(): they are properties of the data, not repaired.
#pragma once

#include <string>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

struct ReadMeshOptions {
  // Vertices closer than this fraction of the bounding-box diagonal are welded into one. 0 welds only
  // exactly coincident positions; a negative value disables welding.
  double weld_tolerance = 1e-7;
  // Drop faces of zero area (after welding).
  bool remove_degenerate_faces = true;
  // Drop vertices referenced by no face.
  bool remove_unreferenced_vertices = true;

  // False with a reason in *why when a field is out of range.
  bool is_valid(std::string* why) const;
};

// Reads the mesh in `path`; the format is chosen by the file extension (case-insensitive).
// Throws IoError (naming the file and the problem) when the file is missing, empty, truncated, not of its
// format, holds no triangles, or has non-finite coordinates; InvalidInput when the options are invalid.
Mesh read_mesh(const std::string& path, const ReadMeshOptions& options = {},
               const Reporter& reporter = silent_reporter());

// The clean-up of steps 2-4 above applied to raw arrays (used by the readers and by generated meshes).
// Warnings about each repair go to the reporter, prefixed by `what` (e.g. the file name).
Mesh clean_mesh(Eigen::MatrixX3d V, Eigen::MatrixX3i F, const ReadMeshOptions& options = {},
                const Reporter& reporter = silent_reporter(), const std::string& what = "mesh");

}  // namespace hskel
