// Static normal compression of the joint (Resende et al. 2010, Sect. 3.1):
// downward stress on the top strip (ball forces of Eq. 7), bottom strip
// fixed, lateral strips held horizontally; each increment relaxed to static
// equilibrium (relax.hpp).
//
// Closure is the joint's share of the top-strip displacement: the same
// loading is applied to the unjointed specimen, and
//   closure(s) = [u_joint(s) - u_joint(s0)] - [u_intact(s) - u_intact(s0)]
// with s0 the first stress of the schedule, so the rock's own deformation
// over the whole gauge (the specimen height) is removed. The static
// tangent stiffness is d sigma / d closure (Pa/m) by central differences.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "bpm/model.hpp"
#include "bpm/relax.hpp"

namespace bpm {

struct JointCompressParams {
  std::vector<double> stresses;  // Pa, increasing, compression positive
  std::vector<double> required;  // Pa, the stresses whose intact states are kept too
  RelaxSettings relax;
  // Mean force ratio at the required stresses, which start the wave runs:
  // a static residual R leaves long-wavelength motion of order R once the
  // masses are physical and damping is off, and the quiet transition of
  // joint_dynamic.hpp then pays for it. Measured on the 45k-ball specimen at
  // 120 MPa: from R = 1e-4 the transition takes 30,000 steps, from 1e-5
  // 20,000, and relaxing from 1e-4 to 1e-5 costs 5,600 static steps.
  double required_ratio = 1e-4;
  bool is_required(double stress) const;
  // schedule: n_increments stresses spaced geometrically from stress_min to
  // stress_max (denser at low stress), merged with the required stresses
  static JointCompressParams from_json(const json& j);
};

struct CompressionPoint {
  double stress = 0.0;            // Pa
  double top_displacement = 0.0;  // m, mean downward displacement of the top strip
  std::size_t joint_contacts = 0; // joint-law contacts in compression
  std::size_t second_branch = 0;  // of which past d_radius * r_min (Fig. 8)
  RelaxResult relax;
};

using IncrementHook = std::function<void(const Model&, const CompressionPoint&)>;

// Loads the model through the schedule; calls `hook` after every increment.
std::vector<CompressionPoint> compress_normal(Model& m, const JointCompressParams& p,
                                              const IncrementHook& hook = {});

// The joint report: closure, tangent stiffness, contact counts, as JSON
// with a "metrics" list (stiffness at the paper's stresses in Pa/m).
json closure_report(const std::vector<CompressionPoint>& joint,
                    const std::vector<CompressionPoint>& intact);

// The whole joint test of `compress --params {mode: joint, joint: {...},
// compression: {...}}`: cuts the joint into the intact specimen `m`, loads a
// copy of the intact specimen and then the jointed one through the same
// schedule, writes <out_dir>/states/<stress>MPa.bin after every increment
// (and <out_dir>/states/intact/<stress>MPa.bin, the intact specimen, at the
// required stresses: the wave runs' unjointed reference), and returns the
// closure report with the joint report and contact maps.
json run_joint_compression(Model& m, const json& params, const std::string& out_dir);

// Joint-law contacts of the model now: wall-ball positions in contact and in
// the second branch, for the contact maps of Fig. 10a.
json joint_contact_map(const Model& m);

}  // namespace bpm
