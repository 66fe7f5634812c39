// The labelled retrieval collection built from the project's shared data (../shared/data, its SOURCES.md),
// for the shape-retrieval benchmark of paper §4.4 (`hskel retrieve-benchmark`): each character is a class and
// its poses are the members, from the sets of shared_datasets.h:
//   horse        the 11 horse poses (horse-16's first 11) and the 12 gallop frames: one horse, one class (a
//                pose-invariant signature should not tell a galloping horse from a standing one; as a class
//                of its own the gallop would be scored as a miss whenever it finds the same horse standing)
//   cat, lion, crane, samba, wolf, cow, cheburashka, fox (the Fox's 8 Run frames)
//   cylinder, cube (optional): hyperspectral-skinning-gt's bent primitives, rest mesh and every posed mesh
// Remeshing: every shape gets a triangulation of its own, its holes closed, (the given poses of one character
// share one, which would give the class away), through a hook (CGAL's isotropic remeshing in the CLI) at one
// target triangle count for the whole collection, the edge length jittered per shape from a fixed seed as
// run_benchmark.h does.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"

namespace hskel {

struct LabelledShape {
  std::string name;   // unique, e.g. "horse-07"; also the remeshed file's stem
  std::string label;  // the class
  std::string file;   // where the mesh comes from
  Mesh mesh;
};

struct RetrievalSetOptions {
  bool gallop_is_horse = true;  // the gallop frames join the horse class (false: a class "horse-gallop")
  bool primitives = false;      // add the cylinder and the cube classes
  int faces = 20000;            // target triangles per remeshed shape
  double edge_jitter = 0.1;     // each shape's edge length is the base x (1 + edge_jitter u), u in [-1, 1]
  unsigned seed = 1;            // fixes u
  // Holes are closed before remeshing, as in the SHREC watertight track: a surface with holes has another
  // Euler characteristic, hence another conformal factor (its target curvature 2 pi chi / A), and the classes
  // whose meshes have holes (the horse, the wolf's eye sockets) would be told apart by that defect.
  bool watertight = true;
  bool is_valid(std::string* why) const;
};

// The shapes as given. Throws IoError naming the folder or file when the data cannot be read.
std::vector<LabelledShape> load_retrieval_set(const std::string& data_dir,
                                              const RetrievalSetOptions& options = {},
                                              const Reporter& reporter = silent_reporter());

// Every shape remeshed by `remesh` (mesh, target edge length, fill the holes first) to about options.faces
// triangles: the edge of equilateral triangles tiling the shape's area with that count, x 1.08 (CGAL leaves
// edges shorter than asked, run_benchmark.cpp), x (1 + edge_jitter u). Progress: stage "remesh". Throws
// InvalidInput for invalid options; a remeshing failure is rethrown with the shape's name.
std::vector<LabelledShape> remesh_retrieval_set(const std::vector<LabelledShape>& shapes,
                                                const std::function<Mesh(const Mesh&, double, bool)>& remesh,
                                                const RetrievalSetOptions& options = {},
                                                const Reporter& reporter = silent_reporter());

// The labels file of `hskel retrieve --labels`: one line "<name>.obj <class>" per shape.
std::string retrieval_labels(const std::vector<LabelledShape>& shapes);

}  // namespace hskel
