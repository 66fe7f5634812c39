// Source point on every pose (SPEC stage 1, paper §3.2) and automatic source choice (issue 3, item 9).
//
// Identical connectivity (checked, not assumed): the same vertex index. Otherwise an intrinsic,
// triangulation-independent match:
//   tips         persistent maxima of the centricity c(x) = mean geodesic distance from x to a few
//                farthest-point samples (protrusion tips: nose, feet, tail ...);
//   descriptor   of a point x: area-weighted quantiles of the geodesic distance from x, over sqrt(area);
//   match        a source within tip_snap of a reference tip maps to the pose tip with that tip's descriptor;
//                otherwise the source's descriptor is matched against the pose's tips, then refined by trilateration:
//                the pose vertex near that tip whose geodesic distances to the pose's tips best reproduce
//                the reference source's distances to the matching reference tips.
// The match quality is the relative descriptor error |D_k(x) - D_0(s)| / |D_0(s)|.
#pragma once

#include <string>
#include <vector>

#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

struct MapSourceOptions {
  int farthest_samples = 6;       // samples of the centricity function
  double tip_persistence = 0.04;  // relative persistence of a tip of the centricity
  int quantiles = 24;             // descriptor length
  double tip_snap = 0.03;         // a source this close to a tip (/ sqrt(area)) is mapped as that tip
  double pair_tolerance = 0.04;   // choose_source: relative descriptor difference of mirror tips
  double head_radius = 0.15;      // choose_source: neighbourhood radius / sqrt(area)
  bool is_valid(std::string* why) const;
};

struct SourceMatch {
  int vertex = -1;
  double descriptor_error = 0.0;  // relative; 0 for the identical-connectivity path
  std::string method;             // "identical-connectivity", "descriptor"
};

// Protrusion tips of a pose (highest centricity first).
std::vector<int> surface_tips(const PoseGeometry& g, const MapSourceOptions& options = {});

// The reference source `source` mapped onto `pose`. Throws InvalidInput when the pose has no tip.
SourceMatch map_source(const PoseGeometry& reference, int source, const PoseGeometry& pose,
                       const MapSourceOptions& options = {});

struct AutoSource {
  int vertex = -1;
  std::string reason;  // one line for the user
};

// Chooses a source automatically (the paper's one manual step). Tips whose descriptor has a near twin
// (relative difference below pair_tolerance) are mirror images of each other (paired feet, hands, ears);
// the unpaired tips lie on the intrinsic symmetry plane (nose, tail tip, top of a head). Of these, the one
// with the most surface within head_radius x sqrt(area) is chosen: a head is bulkier than a tail tip.
// Falls back to the tip of highest centricity when every tip is paired.
AutoSource choose_source(const PoseGeometry& g, const MapSourceOptions& options = {});

}  // namespace hskel
