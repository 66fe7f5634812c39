// Cross-pose correspondence (issue 35 item 2): every reference vertex gets a point on every pose's surface (a face and
// barycentric coordinates), also when the two triangulations differ.
//
// Intrinsic matching: fields that take the same value at the same material point of every pose (the harmonic
// function f, which the same constraints give every pose, and geodesic distances from matched landmarks: the source
// and the extremities) are read at the reference vertex, and the pose's surface point where they take the nearest
// values is sought: along (f) and around (the distances to the landmarks on either side) the isocurve at once. The
// residual of field l is scaled per reference vertex (scale(v, l)), so that a distance counts relative to its
// length: bending changes a long geodesic more than a short one. The search descends over the pose's vertices from
// the point found for a neighbouring reference vertex (breadth-first over the reference), then solves within the best
// vertex's faces. Identical connectivity (checked by the caller) is the identity.
// Refinement: after skinning, each point moves to the pose's surface point nearest its skinned vertex
// (refine_by_closest_point).
#pragma once

#include <Eigen/Core>

#include "hskel/mesh/closest_point.h"
#include "hskel/mesh/mesh.h"
#include "hskel/rig/rig.h"

namespace hskel {

// Vertex v of `pose` at its own position, as a corner of one of its faces (an unreferenced vertex gets face -1): the
// correspondence of a pose whose connectivity is the reference's.
SurfacePoints identity_correspondence(const Mesh& pose);

// reference_values, scale: #V_ref by L; pose_values: #V_pose by L. Throws InvalidInput for mismatched sizes.
SurfacePoints intrinsic_correspondence(const Mesh& reference, const Eigen::MatrixXd& reference_values,
                                       const Eigen::MatrixXd& scale, const Mesh& pose,
                                       const Eigen::MatrixXd& pose_values);

// Moves each point to the closest point of `pose` to its skinned vertex (skinned: #V by 3; normals: the skinned
// vertices' unit normals) when that is within max_distance of the skinned vertex and the surface there faces the same
// way (normals at less than 90 degrees). Returns how many moved.
int refine_by_closest_point(SurfacePoints& points, const Mesh& pose, const ClosestPointQuery& query,
                            const Eigen::MatrixX3d& skinned, const Eigen::MatrixX3d& normals, double max_distance);

}  // namespace hskel
