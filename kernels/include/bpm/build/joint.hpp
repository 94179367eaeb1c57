// The rock joint (Resende et al. 2010, Sect. 2.5): balls are deleted in a
// band at mid-height until no contact and no bond joins the two halves. The
// balls of each half near the gap become the joint walls; any contact that
// forms between the two halves uses the bilinear joint law (Fig. 8).
#pragma once
#include <optional>

#include "bpm/build/joint_profile.hpp"
#include "bpm/core/model.hpp"

namespace bpm {

struct JointParams {
  double height_fraction;   // 1, joint position as a fraction of the specimen height
  double band_half_width;   // m, balls with centres closer than this to the joint line go first
  double wall_gap;          // m, a ball is a wall ball when its surface is within this of the other half
  // Which ball of the pairs that still join the halves (touching or bonded
  // across the line) goes:
  //   kNearer: of each pair, the ball nearer the line, in rounds until none
  //            is left;
  //   kFewest: a greedy smallest cover of the pairs, the ball in the most
  //            pairs first (the smaller ball on ties). It deletes fewer balls
  //            and leaves faces that meet at more points: in the paper's
  //            specimen 54 balls against 62, and 8 pairs within 100 um of
  //            touching against 2.
  enum class Deletion { kNearer, kFewest } deletion = Deletion::kFewest;  // "deletion", required
  JointBilinearLaw::Params law;
  // kn_N_per_m / ks_N_per_m of the law are the rock's (law 0 of the model).
  // "profile", optional: the cut follows the line y = joint height + z(x)
  // of this profile over the specimen width (docs/joint_profiles.md#the-cut).
  // Without one the line is straight, the paper's cut.
  std::optional<JointProfile> profile;
  // m, "upper_offset_m", optional (0): the upper wall follows the profile
  // shifted right by this, lifted until it touches the lower wall at one
  // point, which mismatches the walls. At most the width either way.
  double upper_offset = 0.0;
  static JointParams from_json(const json& j, const Model& rock);
};

// Cuts the joint in place; returns the report (deleted balls, apertures,
// roughness, wall sizes, the wall profiles) with a "metrics" list; with a
// profile also "surface", the roughness of the walls' ball surfaces beside
// that of the profile they were cut along.
// Adds groups "joint_upper" and "joint_lower" (the walls), "upper" and
// "lower" (the halves), the joint law as law 1 and the pair rule.
json cut_joint(Model& m, const JointParams& p);

}  // namespace bpm
