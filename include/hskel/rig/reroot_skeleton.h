// The rig's hierarchy: which joint is its root, and the skeleton re-rooted there. A harmonic field's skeleton is
// rooted at its source (the top of a head, a nose); an animator expects the root at the body's central junction (a
// pelvis or a chest), so that the hips carry the legs and the chest the arms.
#pragma once

#include <string>
#include <vector>

#include "hskel/rig/rig.h"

namespace hskel {

// The central junction: of the joints with three or more bones (parent and children), the one whose summed
// distance along the bones to every other joint is least, on the reference pose (a median of the tree). A skeleton
// without such a joint takes its most central joint. `name`, when not empty, picks a joint by name instead; throws
// InvalidInput naming the known joints when there is none of that name.
int rig_root(const RigSkeleton& skeleton, int reference = 0, const std::string& name = "");

// The same skeleton with `root` as its root: the parents along the path from the old root are reversed. Joint
// indices, names and positions do not change. Throws InvalidInput when root is out of range.
RigSkeleton reroot_skeleton(const RigSkeleton& skeleton, int root);

// The joints breadth-first from the root (children in index order).
std::vector<int> breadth_first_order(const RigSkeleton& skeleton);

}  // namespace hskel
