// Harmonic field of one pose (SPEC stages 2-3, paper §3.3).
//
//   1. Poisson field   L p = M H, p(source) = 0, H the signed mean curvature. p >= 0 grows away from the source
//                      and its local maxima sit at the extremities (feet, tail tip, fingers) (Dong et al.).
//   2. Extremities     local maxima of p, kept when their topological persistence in the superlevel-set
//                      filtration of p is at least min_persistence x (max p - min p) (this removes the bumps
//                      of a noisy p without a mesh-dependent radius), then clustered: a maximum within
//                      cluster_radius x sqrt(area) (geodesic) of a higher kept one joins its cluster.
//   3. Symmetry        extremities whose geodesic distance to the source differs by at most
//                      symmetry_tolerance (relative) share one boundary value: the mean of their p. (The
//                      skeleton extraction regroups them by mirror twins instead: group_mirror_twins.h.)
//   4. Harmonic        L f = 0 with f(source) = 0 and f(extremity) = its value, normalised to [0, 1] by the
//                      largest value.
// Constraint discs: a Dirichlet value on a single vertex makes the discrete solution behave like log(r / h)
// near it, so the field far away would depend on the mesh resolution h and most isovalues would crowd around
// the constraints. Every constraint (the source in steps 1 and 4, the extremities in step 4) therefore holds
// on the vertices within constraint_radius x sqrt(area) of its vertex (edge-path distance; at least the
// vertex itself). In step 4 a mesh coarser than the discs is first refined around their centres
// (constraint_max_edge), so that each disc holds rings of vertices and not its centre alone; this keeps f the
// same function of the surface whatever the triangulation. (Step 1's disc is not refined: p only ranks the
// extremities and sets their values, and refining it moved the cheburashka's joints; docs/tuning-log.md.)
// Inside a disc the value moves by 1e-9 x (distance / radius) away from the centre's value, towards the
// outside values, so the centre stays the unique extremum of f and the disc holds no spurious critical
// vertex.
// Domain: the connected component holding the source. Vertices of other components (the wolf's eyes) get
// NaN in p and f, and a warning is logged.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/geometry/heat_geodesic.h"
#include "hskel/geometry/intrinsic_delaunay.h"
#include "hskel/mesh/mesh.h"
#include "hskel/solver/cholesky_solver.h"

namespace hskel {

struct HarmonicFieldOptions {
  // Persistence a maximum of p needs to count as an extremity, as a fraction of the range of p [hskel]. It
  // lies between a noisy surface's bumps and the smallest real extremity, so that a bump is not an extremity
  // on one triangulation and not on another (docs/tuning-log.md). 0: every maximum.
  double min_persistence = 0.0075;
  // Maxima closer than this (geodesic, as a fraction of sqrt(surface area)) to a higher one are merged
  // [paper §3.3]. 0: none merged.
  double cluster_radius = 0.1;
  // Extremities whose geodesic distance to the source differs by at most this fraction share a value
  // [paper §3.3].
  double symmetry_tolerance = 0.05;
  // Radius of the constraint discs (fraction of sqrt(surface area)) [hskel]; 0 = single vertices as in the
  // paper.
  double constraint_radius = 0.015;
  // Longest edge left within 1.5 constraint radii of a disc's centre when f is solved, as a fraction of the
  // radius; coarser meshes are solved on a copy refined there (refine_near.h) [hskel]. 0 = no refinement.
  double constraint_max_edge = 0.5;
  HeatGeodesicOptions geodesic;
  CholeskySolverOptions solver;

  bool is_valid(std::string* why) const;
};

// One Dirichlet constraint of the harmonic function: a boundary vertex at an extremity.
struct Extremity {
  int vertex = -1;          // vertex index in the pose
  double poisson = 0.0;     // p(vertex)
  double persistence = 0.0; // relative persistence of the maximum (1 for the global maximum)
  double geodesic = 0.0;    // geodesic distance to the source
  int symmetry_group = -1;  // extremities of one group share `value`
  double value = 0.0;       // boundary value of f, in (0, 1] after normalisation
};

// The per-mesh operators, built once and shared by every stage (STYLE.md "Factor once").
struct MeshOperators {
  // The intrinsic Delaunay triangulation of the mesh (hskel/geometry/intrinsic_delaunay.h). L is its cotan
  // Laplacian: the Poisson, harmonic and heat-geodesic solves then do not depend on how obtuse the mesh's own
  // triangles are. The mean curvature, an extrinsic quantity, comes from the mesh's own cotan Laplacian.
  IntrinsicTriangulation triangulation;
  Eigen::SparseMatrix<double> L;   // cotangent Laplacian of `triangulation` (PSD)
  Eigen::VectorXd vertex_area;     // lumped mass
  Eigen::VectorXd mean_curvature;  // signed H
  Eigen::VectorXd gaussian_curvature;
  // An elimination order of L's pattern (elimination_order in hskel/solver/cholesky_solver.h), shared by every
  // factorisation of this mesh's systems.
  Eigen::VectorXi elimination_order;
};
MeshOperators mesh_operators(const Mesh& mesh);

// p with L p = M H, p(source) = 0 on the source's component (NaN elsewhere). Throws InvalidInput for a
// bad source, SolverFailure if the solve fails.
// `factorisation` (optional) receives the factored L with the source disc fixed, for reuse (e.g. by
// HeatGeodesicSolver::distance_with).
Eigen::VectorXd poisson_field(const Mesh& mesh, const MeshOperators& ops, int source,
                              const HarmonicFieldOptions& options = {},
                              std::shared_ptr<const CholeskySolver>* factorisation = nullptr);

// Extremities of p (steps 2-3 above), highest p first. from_source: #V geodesic distance to the source.
// Clustering measures distances along mesh edges within the (small) cluster radius.
std::vector<Extremity> find_extremities(const Mesh& mesh, const MeshOperators& ops, const Eigen::VectorXd& p,
                                        int source, const Eigen::VectorXd& from_source,
                                        const HarmonicFieldOptions& options = {});

// Each extremity's value: the mean p of its symmetry group, divided by the largest such mean (step 3's values
// for whatever grouping is set). Throws InvalidInput when an extremity has no group, SolverFailure when no value
// is positive.
void assign_boundary_values(std::vector<Extremity>& extremities);

// f with L f = 0, f(source) = 0, f(e.vertex) = e.value; values are used as given (normalise them first).
// NaN outside the source's component. Throws InvalidInput when a constraint vertex is out of range or not
// in the source's component. `L` and `elimination_order` are the mesh's; where options.constraint_max_edge asks
// for a refinement, the refined copy's own are built instead.
Eigen::VectorXd harmonic_function(const Mesh& mesh, const Eigen::SparseMatrix<double>& L, int source,
                                  const std::vector<Extremity>& constraints, const HarmonicFieldOptions& options = {},
                                  const Eigen::VectorXi* elimination_order = nullptr);

// The constraint disc of `center`: vertices within `radius` along mesh edges with their distance, nearest
// first.
std::vector<std::pair<int, double>> constraint_disc(const Mesh& mesh, int center, double radius);

struct HarmonicFieldResult {
  int source = -1;
  Eigen::VectorXd f;                 // #V harmonic function in [0, 1] (NaN outside the source's component)
  Eigen::VectorXd poisson;           // #V p
  std::vector<Extremity> extremities;
  MeshOperators operators;
  // Seconds spent: operators (L, M, H, K), factorisations + Poisson, extremities, harmonic solve.
  double seconds_operators = 0.0, seconds_poisson = 0.0, seconds_extremities = 0.0, seconds_harmonic = 0.0;
};

// All of the above for one pose. Throws InvalidInput (bad options or source), SolverFailure.
HarmonicFieldResult harmonic_field(const Mesh& mesh, int source, const HarmonicFieldOptions& options = {},
                                   const Reporter& reporter = silent_reporter());

}  // namespace hskel
