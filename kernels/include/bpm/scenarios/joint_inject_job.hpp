// The joint mode of `dynamic-inject` as one call: the files it reads and
// writes, and the run summary it returns.
//
// --state is the compressed jointed state; the reference is the intact
// specimen compressed to the same stress_Pa (`compress` mode joint writes it
// as states/intact/<stress>MPa.bin, bpm/scenarios/joint_compress.hpp). Both runs get
// the same transition and pulse and record at the same positions
// (bpm/scenarios/joint_dynamic.hpp); the traces are the inputs of `extract-waves` joint
// mode, the snapshots the joint run's ball velocities around the joint while
// the wave crosses it. probes_from and reference_from share one intact
// record between the joints cut into one specimen
// (bpm/scenarios/joint_shared_reference.hpp).
#pragma once
#include <string>

#include "bpm/core/params.hpp"

namespace bpm {

struct JointInjectFiles {
  std::string state, reference_state;                 // read (BPMSTATE)
  std::string traces, reference_traces, snapshots;   // written
  std::string summary;                                // written last (JSON)
  bool from_settled = false;       // both input states are settled ones: no transition
  bool reference_settled = false;  // the reference state alone is a settled one
  std::string settled_joint, settled_reference;  // write the states as settled, if given
  std::string probes_from;     // another joint run's traces: record at its balls
  std::string reference_from;  // that run's intact record, checked, instead of the intact run
};

// Runs the joint and its reference and writes the traces, the snapshots and
// the summary (transitions, wall times, ns per particle-step), which it also
// returns. Bad combinations of files are refused (InputError) before any run;
// once the run has written a file, a later refusal, stop or failed write
// removes every file of the run again and rethrows.
json run_joint_inject_job(const json& params, const JointInjectFiles& files);

}  // namespace bpm
