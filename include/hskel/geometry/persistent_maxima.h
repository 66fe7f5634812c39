// Local maxima of a per-vertex field ranked by topological persistence (superlevel-set filtration with
// union-find; ties broken by vertex index, "simulation of simplicity", so every maximum is strict).
// A maximum's persistence is how far the field descends before its superlevel component merges with one
// holding a higher maximum, relative to the field's range; the global maximum gets 1. Noise bumps have a
// small persistence whatever the mesh resolution, which makes this a triangulation-independent filter.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/mesh/mesh.h"

namespace hskel {

struct PersistentMaximum {
  int vertex = -1;
  double persistence = 0.0;  // in [0, 1], relative to max - min of the field on the component
};

// Maxima of `field` on the vertices of `component` (-1 = all referenced vertices) whose persistence is at
// least `min_persistence`, highest field value first.
std::vector<PersistentMaximum> persistent_maxima(const Mesh& mesh, const Eigen::VectorXd& field, int component,
                                                 double min_persistence);

}  // namespace hskel
