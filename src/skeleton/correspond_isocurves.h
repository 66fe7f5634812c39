// Stage 5 of the extraction: corresponding isocurves along every consensus branch, in every pose (paper §3.4,
// SPEC stage 5). An isocurve of the reference on a uniform level corresponds to the one of each pose on the
// same branch at that level, or within correspondence.curvature_window levels where ∫K dl matches clearly
// better. Leaf branches are then cut by limb sections instead (cut_limb_sections.h). Symmetric leaf branches
// (one symmetry group, and mirror twins by their distance descriptors) form a symmetry class: they share
// their joints in stage 6.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "harmonic_fields.h"
#include "hskel/core/reporter.h"
#include "hskel/reeb/level_sets.h"
#include "pipeline.h"
#include "reeb_trees.h"

namespace hskel {

// One corresponding isocurve along a branch, in every pose: an isocurve of f (a Reeb node) or a limb section.
struct CorrespondingCurve {
  int uniform_index = -1;  // the reference curve's uniform level; for limb sections, an index
                           // increasing towards the tip, shared by mirror twins (kLimbSectionIndex)
  double value = 0.0;      // f on the reference's curve (its isovalue, or its mean along a section)
  std::vector<const Isocurve*> curve;  // per pose
};

// Limb sections' indices: kLimbSectionIndex - j for the section j steps from the tip, so that they increase
// towards the tip like uniform levels and mirror twins share them.
constexpr int kLimbSectionIndex = 1 << 20;

struct Correspondence {
  std::vector<std::vector<CorrespondingCurve>> branch;  // per branch, from its root end; points into the Reeb
                                                        // graphs (stage 4) and `sections`
  std::vector<int> symmetry_class;                      // per branch, -1 for none
  std::vector<bool> limb;                               // per branch: cut by limb sections
  std::vector<Eigen::Vector3d> source_cap;              // per pose, the centre of the source's cap, or empty
  std::vector<std::vector<std::vector<Isocurve>>> sections;  // [branch][pose][j]: the limb sections
  Correspondence() = default;
  Correspondence(Correspondence&&) =
      default;  // moves keep the pointers into `sections` valid; copies would not
  Correspondence& operator=(Correspondence&&) = default;
};

// Stage 5a (isocurves of f, and the symmetry classes) then 5b (cut_limb_sections, when
// correspondence.limb_sections).
Correspondence correspond_isocurves(const PipelinePoses& poses, const HarmonicFields& fields,
                                    const ReebTrees& trees, const ExtractOptions& options,
                                    const Reporter& reporter);

}  // namespace hskel
