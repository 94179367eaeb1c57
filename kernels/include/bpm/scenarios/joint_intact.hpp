// The intact reference of a joint compression, as a file: the intact
// specimen's points and probes through the schedule, so that several joints
// cut into the same specimen and loaded through the same schedule share one
// intact run (docs/roughness_study.md#one-intact-run).
#pragma once
#include <string>
#include <vector>

#include "bpm/scenarios/joint_compress.hpp"

namespace bpm {

struct IntactReference {
  std::vector<CompressionPoint> points;
  std::vector<ProbePoint> probes;
};

// What the intact run depends on: the specimen's balls (a fingerprint of their
// positions and radii), the joint height, the gauge, the schedule and how each
// increment and probe is relaxed.
json intact_conditions(const Model& intact, double joint_y, const JointCompressParams& p);

// <dir>/intact.json: the conditions, the points and the probes, every double
// written so that it reads back to the same bits.
void save_intact_reference(const std::string& dir, const json& conditions,
                           const IntactReference& r);

// Reads <dir>/intact.json; an InputError naming the file and the first
// condition that differs from `conditions`.
IntactReference load_intact_reference(const std::string& dir, const json& conditions);

}  // namespace bpm
