// Stage 5b of the extraction: leaf branches (limbs) cut by limb sections (limb_sections.h) instead of the
// isocurves of f [hskel]. A limb's sections run, at the same distances from its tip in every pose, from the
// farthest point from the tip of the limb's loop of f correspondence.limb_saddle_offset level spacings past
// its split saddle (where the limb meets the body; the median over the poses), on towards the body while
// their radius stays within correspondence.limb_growth of the radius there, to the tip's cap (the first
// section pi/2 local radii from the tip: a hemispherical cap's rim, around the centre of the tip's sphere,
// where a bone ends). The root joint goes to the centre of the source's cap likewise.
#pragma once

#include "correspond_isocurves.h"

namespace hskel {

// Replaces the isocurves of every limb long enough for correspondence.limb_sections by its sections (and
// marks it in corr.limb), and sets corr.source_cap.
void cut_limb_sections(const PipelinePoses& poses, const HarmonicFields& fields, const ReebTrees& trees,
                       const ExtractOptions& options, Correspondence& corr, const Reporter& reporter);

}  // namespace hskel
