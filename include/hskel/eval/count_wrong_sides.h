// Left and right across triangulations, where the truth is known: the poses as given share one triangulation,
// so a vertex index names the same material point in every pose. Each pose was remeshed on its own and its
// extremities found there; mapped back to the given pose (nearest vertex), extremity e of pose k must be the
// material point of extremity e of the reference. Farther than max_distance x the pose's bounding-box diagonal
// counts as a wrong side (a swapped twin, or another limb).
#pragma once

#include <vector>

#include "hskel/mesh/mesh.h"

namespace hskel {

struct SideCount {
  int wrong = 0;   // extremity-pose pairs on another limb than the reference's
  int checks = 0;  // extremities x (poses - 1)
};

// given, remeshed: one mesh per pose (the given ones sharing one triangulation); extremities: per pose, the
// extremity vertices on the remeshed pose, in the reference's order. Throws InvalidInput on size mismatch,
// given poses of different connectivity, or an extremity vertex out of range.
SideCount count_wrong_sides(const std::vector<Mesh>& given, const std::vector<Mesh>& remeshed,
                            const std::vector<std::vector<int>>& extremities, int reference, double max_distance);

}  // namespace hskel
