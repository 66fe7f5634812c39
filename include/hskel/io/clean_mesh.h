// Clean-up shared by every mesh reader (and usable on generated meshes), in this order, each step a
// documented repair logged as a warning with its count:
//   1. vertices at the same position (within weld_tolerance x bbox diagonal) are welded onto the
//      lowest-numbered one, because per-corner attributes (OBJ `vn`/`vt` indices, glTF and STL triangle
//      soups) must not split the surface;
//   2. faces that became degenerate (a repeated vertex, or zero area) and duplicate faces (the same three
//      vertices in any order) are dropped, keeping the first;
//   3. unreferenced vertices are dropped.
// Surviving vertices keep their relative order, so a file without duplicates keeps its numbering (per-vertex
// data such as skinning weights refers to it).
#pragma once

#include <Eigen/Core>
#include <string>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

struct ReadMeshOptions {
  // Vertices closer than this fraction of the bounding-box diagonal are welded into one. 0 welds only
  // exactly coincident positions; a negative value disables welding. Must be below 1.
  double weld_tolerance = 1e-7;
  // Drop faces of zero area (after welding). Faces with a repeated vertex are always dropped: Mesh rejects
  // them.
  bool remove_degenerate_faces = true;
  // Drop vertices referenced by no face.
  bool remove_unreferenced_vertices = true;

  // False with a reason in *why when a field is out of range.
  bool is_valid(std::string* why) const;
};

// The clean-up above applied to raw arrays.
//   V  #V by 3 vertex positions (finite)
//   F  #F by 3 vertex indices into V
// Warnings about each repair go to the reporter, prefixed by `what` (e.g. the file name). Throws
// InvalidInput (message prefixed by `what`) when the options are invalid, an index is out of range, a
// coordinate is not finite, or no face survives.
Mesh clean_mesh(Eigen::MatrixX3d V, Eigen::MatrixX3i F, const ReadMeshOptions& options = {},
                const Reporter& reporter = silent_reporter(), const std::string& what = "mesh");

}  // namespace hskel
