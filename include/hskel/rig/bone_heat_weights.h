// Bone-heat skinning weights (Baran & Popović, "Automatic rigging and animation of 3D characters", SIGGRAPH 2007, as
// in Pinocchio's attachment; the paper's §4.3 weights). For each influence i, with H the diagonal matrix of 1/d(v)^2
// (d(v): the distance from vertex v to its nearest bone that it sees) and p_i(v) = 1 where influence i owns that bone,
//   (L + M H) w_i = M H p_i,
// L the cotan Laplacian (PSD) of the intrinsic Delaunay triangulation and M the lumped mass: one factorisation, a
// solve per influence. M H has no unit, so the weights do not depend on the mesh's scale; the mesh is also measured at
// unit diagonal. With L an M-matrix (intrinsic Delaunay) the weights lie in [0, 1] and sum to 1. Visibility: a bone
// is seen from v when the segment from v to the bone's nearest point crosses no triangle (Embree rays, ray_caster.h).
// Where Blender's version fails this does not: a vertex, or a whole shell, that sees no bone takes its nearest bone;
// unreferenced vertices and vertices of zero area take their nearest bone's weight directly; degenerate triangles
// are handled by the intrinsic triangulation.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/mesh/mesh.h"
#include "hskel/rig/rig.h"
#include "hskel/solver/cholesky_solver.h"

namespace hskel {

// The bone segments an influence owns, on the mesh's pose.
using BoneSegments = std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>;

struct BoneHeatOptions {
  bool visibility = true;        // false: every vertex takes its nearest bone, seen or not [paper §4.3: seen]
  double tie_tolerance = 1e-6;   // influences within (1 + this) of the nearest seen bone share a vertex [hskel]
  double min_weight = 1e-3;      // weights under this are dropped before the largest four are kept [hskel]
  double ray_margin = 1e-5;      // rays start and stop this far (/ diagonal) from their ends [hskel]
  CholeskySolverOptions solver;
};

// bones: per influence, its segments (at least one influence with at least one segment). ops: the mesh's operators,
// or null to build them. Throws InvalidInput for an empty skeleton or non-finite bones, SolverFailure.
SkinWeights bone_heat_weights(const Mesh& mesh, const std::vector<BoneSegments>& bones,
                              const BoneHeatOptions& options = {}, const MeshOperators* ops = nullptr,
                              const Reporter& reporter = silent_reporter());

// The largest `max_influences` weights of each row of a dense #V by #influences matrix, those under min_weight
// dropped (but the largest), renormalised to sum 1.
SkinWeights sparsify_weights(const Eigen::MatrixXd& dense, double min_weight,
                             int max_influences = SkinWeights::kMaxInfluences);

}  // namespace hskel
