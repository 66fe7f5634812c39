// Source point on every pose (SPEC stage 1, paper §3.2) and automatic source choice (issue 3, item 9).
//
// Identical connectivity (checked, not assumed): the same vertex index. Otherwise an intrinsic,
// triangulation-independent match:
//   tips         persistent maxima of the centricity c(x) = mean geodesic distance from x to a few
//                farthest-point samples (protrusion tips: nose, feet, tail ...);
//   descriptor   of a point x: area-weighted quantiles of the geodesic distance from x, over sqrt(area);
//   tip match    reference tips matched one-to-one to the pose's tips by their mutual geodesic distances, their
//                descriptors and their bulk (area near the tip);
//   bulk         of a point x: the area within geodesic distance r of x, over the area, at the radii
//                bulk_radii x head_radius x sqrt(area), from the distance's linear interpolant (sublevel_areas):
//                how the area around x grows tells a muzzle from a hoof or the top of a head;
//   source       trilaterated: the pose vertex whose geodesic distances to the matched far tips (feet, tail)
//                best reproduce the reference source's (trimmed least squares); a vertex elsewhere that fits
//                nearly as well (candidate_fit_ratio) and whose descriptor and bulk are clearly nearer the
//                source's replaces it; refined within refine_radius to the sampled vertex whose descriptor and
//                bulk are nearest the source's; a source on a tip (the nose) then snaps to the pose tip whose
//                descriptor and bulk are nearest the source's, unless that tip's shape cost is a quarter higher
//                than the vertex's own.
// The match quality is the relative descriptor error |D_k(x) - D_0(s)| / |D_0(s)|.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

struct MapSourceOptions {
  // The paper maps the source by an intrinsic descriptor it leaves open (§3.2): every choice here is [hskel].
  int farthest_samples = 6;       // samples of the centricity function [hskel]
  double tip_persistence = 0.04;  // relative persistence of a tip of the centricity [hskel]; 0: every maximum
  int quantiles = 24;             // descriptor length [hskel]
  double tip_snap = 0.03;         // a source this close to a tip (/ sqrt(area)) is mapped as that tip [hskel]
  // choose_source: tips nearer than this (geodesic / sqrt(area)) to a more persistent one are one tip [hskel]; 0: off
  double tip_cluster_radius = 0.1;
  double pair_tolerance = 0.06;   // choose_source: relative descriptor difference of mirror tips [hskel]
  double head_radius = 0.15;      // bulk and snap neighbourhood radius / sqrt(area) [hskel]
  // choose_source: |log| of the bulk ratio (at head_radius) of mirror tips [hskel].
  double pair_bulk_tolerance = 0.2;
  // choose_source: samples of the centricity when farthest_samples show one end of the body [hskel].
  int retry_samples = 12;
  // choose_source: a tip is on the symmetry plane if its geodesic distances to the two members of every
  // mirror pair differ by less than this fraction of their mean [hskel].
  double midline_tolerance = 0.15;
  // choose_source: unpaired tips closer than this many head_radius are one end of the body [hskel].
  double end_radius = 2.0;
  // Radii of the bulk, in head_radius: the shape cost adds |log| of each bulk's ratio to the reference's
  // [hskel].
  std::vector<double> bulk_radii{1.0 / 3.0, 0.5, 2.0 / 3.0, 1.0, 1.5, 2.0};
  // The mapped source is refined by shape among this many vertices within refine_radius (geodesic, /
  // sqrt(area)), then within a third of it [hskel]. 0: no refinement.
  int refine_samples = 16;
  double refine_radius = 0.05;
  // Before that, up to candidate_samples vertices elsewhere whose trilateration fit is within
  // candidate_fit_ratio of the best are scored by shape too [hskel]. 0 samples: none.
  int candidate_samples = 12;
  double candidate_fit_ratio = 4.0;
  bool is_valid(std::string* why) const;
};

// How a pose's source was found.
enum class SourceMethod {
  given,                    // given by the user
  automatic,                // chosen on the reference (choose_source)
  identical_connectivity,   // the reference's vertex index, the connectivity being identical
  descriptor,               // mapped by descriptor (SourceMapper)
  descriptor_other_side,    // mapped, then moved to the reference's side of the symmetry plane
  descriptor_mapped_again   // mapped again from more samples when the extremities did not match
};
// "given", "automatic", "identical-connectivity", "descriptor", "descriptor, other side", "descriptor, mapped again"
const char* to_string(SourceMethod method);

struct SourceMatch {
  int vertex = -1;
  double descriptor_error = 0.0;  // relative; 0 for the identical-connectivity path
  SourceMethod method = SourceMethod::descriptor;  // identical_connectivity or descriptor
};

// Protrusion tips of a pose (highest centricity first).
std::vector<int> surface_tips(const PoseGeometry& g, const MapSourceOptions& options = {});

// Maps one reference source onto any number of poses; the reference's tips and distances are computed once
// (on the first pose that needs them). Throws InvalidInput for invalid options or a source out of range;
// map() throws InvalidInput when a pose has no tip. map() may be called concurrently.
class SourceMapper {
 public:
  SourceMapper(const PoseGeometry& reference, int source, const MapSourceOptions& options = {});
  SourceMatch map(const PoseGeometry& pose) const;
  // map()'s local refinement by shape alone, from `vertex` (a source placed by other means). Throws InvalidInput
  // for a vertex out of range.
  SourceMatch refine(const PoseGeometry& pose, int vertex) const;

 private:
  struct Reference;
  const Reference& reference() const;  // computed on first use, once for every pose
  std::shared_ptr<Reference> ref_;
};

// The reference source `source` mapped onto `pose` (one SourceMapper query). Throws as SourceMapper.
SourceMatch map_source(const PoseGeometry& reference, int source, const PoseGeometry& pose,
                       const MapSourceOptions& options = {});

struct AutoSource {
  int vertex = -1;
  std::string reason;  // one line for the user
};

// Chooses a source automatically (the paper's one manual step). Tips whose descriptor has a near twin (relative
// difference below pair_tolerance, bulk within pair_bulk_tolerance) are mirror images of each other (paired feet,
// hands, ears); the unpaired tips that lie on the intrinsic symmetry plane (midline_tolerance: equally far from both
// members of every mirror pair) are candidates (nose, chin, tail tip, top of a head), and candidates within
// end_radius of each other are one end of the body's axis. When the tips of the centricity of farthest_samples show
// fewer than two ends, those of retry_samples are used if they show more. The only end is chosen; of several, the
// two farthest apart (geodesic distance between their most persistent tips) are the head and the tail, and the one
// whose most persistent tip has the lower mean geodesic distance is chosen (a tail reaches farther from the body
// than a head), and that tip is the source.
// Falls back to the tip of highest centricity when every tip is paired.
AutoSource choose_source(const PoseGeometry& g, const MapSourceOptions& options = {});

}  // namespace hskel
