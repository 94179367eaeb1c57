#pragma once
// One intact reference record shared by every joint cut into the same
// specimen (docs/roughness_study.md#one-intact-run). The intact run of a
// joint wave test depends on the joint only through the balls it records:
// the same settled intact state, pulse and boundaries give the same record.
// So when every joint records at the same balls (the first joint's probes,
// `probes_from_record`), the first joint's intact record serves the others
// (`shared_reference`) instead of a run of the intact copy per joint.
#include <string>

#include "bpm/core/io.hpp"
#include "bpm/scenarios/joint_dynamic.hpp"

namespace bpm {

// The probes of the joint run that wrote `record` (its sections' heights and
// ball ids), placed at those balls in `jointed`; refused (InputError naming
// `source`) when a ball is missing from `jointed`: the record is not of a
// joint cut into the same specimen, or its probes lie in the cut.
ProbePositions probes_from_record(const Model& jointed, const Traces& record,
                                  const std::string& source);

// `record`, the intact reference a run of another joint wrote (file `source`),
// as this run's reference: refused unless it was recorded at the balls of
// `joint_traces`' sections (and its sample interval, length and channels),
// with `p`'s pulse and stress, from
// the settled state `intact` (its transition report); the sections' probe
// heights, the probe match (to `probes`' positions) and the joint height
// become this run's, as its own reference run would write them.
Traces shared_reference(Traces record, const Model& intact, const JointInjectParams& p,
                        const ProbePositions& probes, const Traces& joint_traces,
                        double joint_height, const std::string& source);

}  // namespace bpm
