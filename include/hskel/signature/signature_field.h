// The scalar field of the shape signature (paper §4.4, SPEC "Shape signature"): the harmonic function of the
// pipeline (harmonic_field.h, paper §3.3), with its constraints chosen automatically, so that a shape without
// a natural source point (a cup, a vase, a chair) gets a signature too and no user input is needed.
//
// Constraints (FieldConstraints):
//   pipeline  the source of choose_source (map_source.h: a protrusion tip on the intrinsic symmetry plane,
//   the
//             head end of the body's axis) and the persistent maxima of the Poisson field L p = M H from it
//             as the extremities, with their values: exactly what `hskel extract` does on its reference pose
//             without
//             --source-vertex. On a surface of revolution (a cup, a vase) the Poisson maxima form a ring
//             whose points are tied up to the mesh's asymmetry, so which of them it keeps is not a property
//             of the surface.
//   centre    the source is the centre of the surface: the vertex of least centricity (the mean geodesic
//   distance
//             to centre_samples farthest-point samples, the first one the point farthest from the vertex
//             nearest the area-weighted centroid). The extremities are the persistent maxima of the Poisson
//             field from it, as in the pipeline: every protrusion, the head too, rises from 0 at the centre
//             to its tip. There is no choice between ends of the body (which end is the head), a discrete
//             choice that can flip between two poses of one character.
//   diameter  a source and a sink at the two ends of the geodesic diameter, found by farthest-point sweeps
//   (from
//             the same intrinsic start), f = 0 at one and 1 at the other; protrusions off the diameter's path
//             are left unconstrained.
// Default: the diameter. Every method makes a discrete choice that can flip between two poses of one
// character when two candidates are nearly equal (which end of the body is the head, which two ends are the
// farthest apart, where the broad minimum of the centricity lies, which Poisson maxima share a value); on the
// poses of the shared data the diameter's ends flip least often and its NL retrieves best, it needs no
// protrusion (a vase, a torus), and it is the cheapest (docs/tuning-log.md, "Shape retrieval"). Every step is
// intrinsic (heat geodesics, the cotan Laplacian, persistence, the signed mean curvature up to bending), so
// the constraints do not depend on the mesh's orientation, scale or vertex numbering, and depend on the
// triangulation only through its discretisation error; the field is then normalised to [0, 1] as in the
// pipeline (the largest extremity value is 1).
// Domain: the largest connected component (PoseGeometry::component); f is NaN elsewhere.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/mesh/mesh.h"
#include "hskel/skeleton/map_source.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

enum class FieldConstraints { pipeline, centre, diameter };
// "pipeline", "centre", "diameter"
const char* to_string(FieldConstraints c);
// The inverse of to_string; throws InvalidInput naming the known values.
FieldConstraints field_constraints_from_string(const std::string& name);

struct SignatureFieldOptions {
  FieldConstraints constraints = FieldConstraints::diameter;  // [hskel]; the paper picks the source by hand
  int centre_samples = 8;   // farthest-point samples of the centricity whose minimum is the centre [hskel]
  int diameter_sweeps = 3;  // farthest-point sweeps that find the diameter's ends [hskel]
  HarmonicFieldOptions harmonic;  // the pipeline's Poisson field, extremities and harmonic solve
  MapSourceOptions map;           // choose_source (pipeline constraints only)
  bool is_valid(std::string* why) const;
};

struct SignatureField {
  Eigen::VectorXd f;                   // #V in [0, 1] on the largest component, NaN elsewhere
  int source = -1;                     // f = 0 there
  std::vector<Extremity> extremities;  // f = value there (the diameter's sink: one extremity of value 1)
  std::string reason;                  // how the source was chosen, one line
};

// The field on `g` (pose_geometry of the mesh: its operators and heat-geodesic solver are reused). Throws
// InvalidInput for invalid options or a shape without an extremity, SolverFailure when a solve fails.
SignatureField signature_field(const PoseGeometry& g, const SignatureFieldOptions& options = {},
                               const Reporter& reporter = silent_reporter());

}  // namespace hskel
