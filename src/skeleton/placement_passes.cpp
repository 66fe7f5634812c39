#include "placement_passes.h"

#include <algorithm>
#include <optional>
#include <string>

#include "drop_rigid_joints.h"
#include "place_at_kinks.h"
#include "plateau_centres.h"
#include "worst_exiting_bone.h"

namespace hskel {
namespace {

// At most this many joints per chain are added where its bones leave the limb.
constexpr int kMaxBoneSplits = 4;

std::string branch_label(const BranchChain& c) { return "branch " + std::to_string(c.members[0]); }

class PlateauCentres : public PlacementPass {
 public:
  explicit PlateauCentres(double fraction) : fraction_(fraction) {}
  const char* name() const override { return "plateau centres"; }
  void place(BranchChain& c, int, const Reporter& reporter) const override {
    if (c.limb || c.joints.empty()) return;
    const std::vector<int> centres = plateau_centres(c.joints, c.score, c.arc, c.allowed, fraction_);
    for (size_t i = 0; i < c.joints.size(); ++i)
      if (centres[i] != c.joints[i])
        reporter.debug(branch_label(c) + ": the score's maximum at uniform level " +
                       std::to_string(c.levels[c.joints[i]]) + " moves to its plateau's centre, " +
                       std::to_string(c.levels[centres[i]]));
    c.joints = centres;
  }

 private:
  double fraction_;
};

class Kinks : public PlacementPass {
 public:
  Kinks(double reach, double chain_reach) : reach_(reach), chain_reach_(chain_reach) {}
  const char* name() const override { return "kinks"; }
  void place(BranchChain& c, int, const Reporter&) const override {
    if (!c.joints.empty())
      c.joints = place_at_kinks(c.joints, c.arc, c.allowed, reach_, chain_reach_, c.paths);
  }

 private:
  double reach_, chain_reach_;
};

class ExitingBones : public PlacementPass {
 public:
  ExitingBones(const ExtractOptions::Placement& o) : o_(o) {}
  const char* name() const override { return "exiting bones"; }
  void place(BranchChain& c, int num_poses, const Reporter& reporter) const override {
    if (c.joints.empty()) return;
    for (int added = 0; added < kMaxBoneSplits; ++added) {
      const std::optional<ExitingBone> exit =
          worst_exiting_bone(c.joints, c.radius, c.allowed, c.paths, num_poses, o_.bone_exit_radii,
                             o_.bone_exit_bend_range_degrees, o_.bone_exit_split_radii);
      if (!exit) break;
      reporter.debug(branch_label(c) + ": the bone over uniform levels " +
                     std::to_string(c.levels[exit->from]) + "-" + std::to_string(c.levels[exit->to]) +
                     " leaves the limb by " + std::to_string(exit->deviation) + " radii; a joint at " +
                     std::to_string(c.levels[exit->split]) + " (" + std::to_string(exit->split_deviation) +
                     " radii, bend range " + std::to_string(exit->bend_range) + " degrees)");
      std::vector<int> seeds = c.joints;
      seeds.insert(std::upper_bound(seeds.begin(), seeds.end(), exit->split), exit->split);
      c.joints = place_at_kinks(seeds, c.arc, c.allowed, o_.kink_reach, o_.chain_reach, c.paths);
    }
  }

 private:
  ExtractOptions::Placement o_;
};

class RigidLimbs : public PlacementPass {
 public:
  explicit RigidLimbs(double degrees) : degrees_(degrees) {}
  const char* name() const override { return "rigid limbs"; }
  void place(BranchChain& c, int num_poses, const Reporter& reporter) const override {
    if (!c.limb || c.joints.empty()) return;
    RigidJointDrop drop = drop_rigid_joints(c.joints, c.paths, num_poses, degrees_);
    for (size_t i = 0; i < drop.dropped.size(); ++i)
      reporter.debug(branch_label(c) + ": no joint at uniform level " +
                     std::to_string(c.levels[drop.dropped[i]]) + ": the limb's bend there varies by " +
                     std::to_string(drop.bend_changes[i]) + " degrees over the poses, under " +
                     std::to_string(degrees_));
    c.joints = std::move(drop.kept);
  }

 private:
  double degrees_;
};

}  // namespace

std::vector<std::unique_ptr<PlacementPass>> placement_passes(const ExtractOptions::Placement& o) {
  std::vector<std::unique_ptr<PlacementPass>> passes;
  if (o.plateau_fraction > 0.0) passes.push_back(std::make_unique<PlateauCentres>(o.plateau_fraction));
  const bool kinks = o.kink_reach > 0.0 || o.chain_reach > 0.0;
  if (kinks) passes.push_back(std::make_unique<Kinks>(o.kink_reach, o.chain_reach));
  // Joints added where bones exit are placed by the kinks' rule, so this pass runs only with it.
  if (kinks && o.bone_exit_radii > 0.0) passes.push_back(std::make_unique<ExitingBones>(o));
  if (o.rigid_bend_degrees > 0.0) passes.push_back(std::make_unique<RigidLimbs>(o.rigid_bend_degrees));
  return passes;
}

void detect_and_place(BranchChain& c, const std::vector<std::unique_ptr<PlacementPass>>& passes,
                      const ExtractOptions::Detection& detection, int num_poses, const Reporter& reporter) {
  c.joints = local_maxima(c.score, c.arc, c.allowed, detection.suppression, detection.threshold);
  for (const auto& pass : passes) pass->place(c, num_poses, reporter);
  std::string found;
  for (int t : c.joints)
    found += " " + std::to_string(c.levels[t]) + " (score " + std::to_string(c.score[t]) + ")";
  reporter.debug(branch_label(c) + " (" + std::to_string(c.members.size()) +
                 " symmetric): D maxima at uniform levels" + found);
}

}  // namespace hskel
