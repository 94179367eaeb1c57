// The lines a joint is cut along and the roughness of the ball surfaces the
// cut leaves (docs/joint_profiles.md#the-cut). Internal to the joint cut.
#pragma once
#include "bpm/build/joint.hpp"

namespace bpm {

// m. Without a profile all three lines are the straight y = y_cut, computed
// as exactly that, so the paper's cut is unchanged to the last bit.
struct CutLines {
  double y_cut = 0.0;  // m, the mean height of the lower line
  double x0 = 0.0;     // m, the specimen's left edge, where the profile's s = 0
  double offset = 0.0; // m, of the upper line along x
  double lift = 0.0;   // m, of the upper line, so that it nowhere dips below the lower one
  const JointProfile* profile = nullptr;

  // top of the lower half: y_cut + z(x - x0)
  double lower(double x) const { return profile ? y_cut + profile->z(x - x0) : y_cut; }
  // bottom of the upper half: y_cut + lift + z(x - x0 - offset)
  double upper(double x) const {
    return profile ? y_cut + lift + profile->z(x - x0 - offset) : y_cut;
  }
  // what tells the halves apart: a ball whose centre is below it is in the lower half
  double divide(double x) const { return profile ? 0.5 * (lower(x) + upper(x)) : y_cut; }
};

CutLines cut_lines(const Box& specimen, const JointParams& p);

// Z2 depends on the sampling interval, and a ball surface is rough at the
// scale of a ball: it is measured at these multiples of the mean diameter.
inline constexpr int kSurfaceSpacingsInDiameters[] = {1, 2, 4, 8};

// "surface" of the cut report: rms height, Z2 and JRC of each half's ball
// surface and of the line it was cut along, sampled at the same points, at
// each of kSurfaceSpacingsInDiameters.
json surface_report(const Model& m, const CutLines& lines, const JointParams& p);

}  // namespace bpm
