// Static normal compression of the joint (Resende et al. 2010, Sect. 3.1):
// downward stress on the top strip (ball forces of Eq. 7), bottom strip
// fixed, lateral strips held horizontally; each increment relaxed to static
// equilibrium (relax.hpp). The measures and why: docs/joint_static.md.
//
// Closure is the joint's share of a deformation: the same loading is applied
// to the unjointed specimen, and
//   closure(s) = [d_intact(s) - d_intact(s0)] - [d_joint(s) - d_joint(s0)]
// with s0 the first stress of the schedule and d a length that shortens
// under load. It is measured two ways: over the whole specimen (d = the top
// strip's height) and over a gauge across the joint (d = the distance
// between the mean heights of two thin bands of balls at +-g from the joint
// plane). The tangent stiffness d sigma / d closure is taken two ways: by
// central differences (whole specimen, the earlier measure) and by a local
// cubic fit of the gauge closure against ln sigma over seven points. The
// Bandis hyperbola is fitted to the gauge closure. At each wave stress the
// incremental stiffness K_inc = 2 dsigma / (closure(+dsigma) - closure(-dsigma))
// is probed on copies of the relaxed states.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "bpm/core/boundary.hpp"
#include "bpm/scenarios/column_balance.hpp"
#include "bpm/core/model.hpp"
#include "bpm/scenarios/relax.hpp"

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
  // The first stress, the closure's zero, takes it too (when tighter than
  // relax.ratio; docs/joint_static.md#the-closures-zero).
  double required_ratio = 1e-4;
  // Pa, 0 for none (key required_balance_Pa): at the required stresses the
  // held bottom must also carry the applied load to within this stress over
  // the width, the residual the mean force ratio cannot see
  // (column_balance.hpp); the corrections' steps count in the increment's.
  double required_balance = 0.0;
  // the gauge: bands of balls whose centres lie within gauge_band of
  // joint_y +- gauge_half_length (m)
  double gauge_half_length = 0.01, gauge_band = 1e-3;
  // the incremental probe: +-probe_stress (Pa) around each required state,
  // relaxed to probe_ratio, then to probe_ratio / 2 for the noise check
  double probe_stress = 2e5, probe_ratio = 1e-6;
  // m, 0 for the whole specimen: the probe runs on the part above a cut this
  // far below the joint plane, held at the cut (joint_probe.cpp)
  double probe_depth = 0.0;
  // key shear_probe (default true): also the +-probe_stress shear probe
  // (K_s_inc); a study that reports no K_s skips it, about 40 % of a rough
  // joint's compression (docs/joint_shear.md#the-static-shear-probe)
  bool shear_probe = true;
  bool is_required(double stress) const;
  // schedule: n_increments stresses spaced geometrically from stress_min to
  // stress_max (denser at low stress), merged with the required stresses
  static JointCompressParams from_json(const json& j);
};

struct CompressionPoint {
  double stress = 0.0;            // Pa
  double top_displacement = 0.0;  // m, mean downward displacement of the top strip
  double gauge_length = 0.0;      // m, upper gauge band's mean y - lower band's (0: no gauge)
  std::size_t joint_contacts = 0; // joint-law contacts in compression
  std::size_t second_branch = 0;  // of which past d_radius * r_min (Fig. 8)
  RelaxResult relax;
  BalanceResult balance;          // corrections 0 unless balanced (required_balance)
};

// The incremental probe of one relaxed state: the gauge length at
// stress + dsigma and stress - dsigma, at the probe ratio and at half of it;
// and the gauge's shear offset under a shear stress of +dsigma and -dsigma on
// the top, with the sides released in x (shear_sides.hpp).
struct ProbePoint {
  double stress = 0.0, delta = 0.0;             // Pa
  double gauge_plus = 0.0, gauge_minus = 0.0;   // m, at probe_ratio
  double gauge_plus_half = 0.0, gauge_minus_half = 0.0;  // m, at probe_ratio / 2
  double shear_plus = 0.0, shear_minus = 0.0;   // m, gauge_shear at probe_ratio
  double shear_plus_half = 0.0, shear_minus_half = 0.0;  // m, at probe_ratio / 2
  long steps = 0, shear_steps = 0;
  std::size_t balls = 0;  // in the probed block (probe_block)
  bool sheared = true;    // the shear probe ran (JointCompressParams::shear_probe)
};

// Called after each increment with the relaxed model and the load path's
// predictor (load_predictor.hpp), which the probes start from.
using IncrementHook = std::function<void(const Model&, const CompressionPoint&, LoadPredictor&)>;

// Adds the groups "gauge_upper" and "gauge_lower": the balls whose centres
// lie within p.gauge_band of joint_y + and - p.gauge_half_length.
void add_gauge_bands(Model& m, double joint_y, const JointCompressParams& p);

// Probes a relaxed state (a copy of `m` is loaded; `m` is not changed).
// `loading`, if given, is the predicted displacement of `m`'s balls under
// the +dsigma probe (LoadPredictor::predict), which the loading probe starts from.
ProbePoint probe_increment(const Model& m, double stress, const JointCompressParams& p,
                           const Displacement* loading = nullptr);
// The part of `m` above joint_y - depth (m), its layer at the cut added to
// the "bottom" strip; `m` itself if the cut would be below the specimen.
Model probe_block(const Model& m, double joint_y, double depth);

// The loading of the compression: bottom strip held, `stress` (Pa) down on
// the top strip, side strips held horizontally.
std::vector<BoundaryCondition> compression_boundaries(const Model& m, double stress);
// N: sigma 2 r_mean t, the load a stress puts on one ball column.
double load_per_ball(const Model& m, double stress);
// m: upper gauge band's mean height minus the lower's; 0 without a gauge.
double gauge_length(const Model& m);
// m: upper gauge band's mean x minus the lower's; 0 without a gauge.
double gauge_shear(const Model& m);
// The shear probe's loading: compression_boundaries with the sides held in y
// and loaded by their x reactions at the model's state, and `shear` (Pa)
// along +x on the top strip.
BoundarySet shear_probe_boundaries(Model& m, double stress, double shear);
// m, the mean centre height of `balls`.
double mean_y(const Model& m, const std::vector<std::uint32_t>& balls);

// Loads the model through the schedule; calls `hook` after every increment.
std::vector<CompressionPoint> compress_normal(Model& m, const JointCompressParams& p,
                                              const IncrementHook& hook = {});

// The joint report (joint_closure.cpp): closure both ways, both tangents,
// the Bandis fit, K_inc at the probed stresses and contact counts, as JSON
// with a "metrics" list (stiffness at the paper's stresses in Pa/m).
json closure_report(const std::vector<CompressionPoint>& joint,
                    const std::vector<CompressionPoint>& intact,
                    const std::vector<ProbePoint>& joint_probes = {},
                    const std::vector<ProbePoint>& intact_probes = {},
                    const JointCompressParams& p = {});

// Bandis, Lumsden & Barton (1983): sigma = K_ni delta / (1 - delta / V_m),
// i.e. delta(sigma) = V_m sigma / (K_ni V_m + sigma). Fitted to closures
// measured from the first stress s0, delta(s) - delta(s0), by least squares
// in closure (Levenberg-Marquardt on ln K_ni, ln V_m).
struct BandisFit {
  double K_ni = 0.0;             // Pa/m, initial normal stiffness
  double V_m = 0.0;              // m, maximum closure
  double rms_residual = 0.0;     // m
  double rms_relative = 0.0;     // 1, over the rms closure
  int iterations = 0;
};
BandisFit fit_bandis(const std::vector<double>& stress, const std::vector<double>& closure);

// d sigma / d closure at each point from a least-squares cubic of closure
// against ln(sigma) over the seven nearest points (the ends use the first or
// last seven), so that the equilibrium noise of one point is averaged over
// seven; a non-positive slope gives 0 (docs/joint_static.md).
std::vector<double> local_fit_tangent(const std::vector<double>& stress,
                                      const std::vector<double>& closure);

// The whole joint test of `compress --params {mode: joint, joint: {...},
// compression: {...}}`: cuts the joint into the intact specimen `m`, loads a
// copy of the intact specimen and then the jointed one through the same
// schedule, writes <out_dir>/states/<stress>MPa.bin after every increment
// (and <out_dir>/states/intact/<stress>MPa.bin, the intact specimen, at the
// required stresses: the wave runs' unjointed reference), and returns the
// closure report with the joint report and contact maps. The intact run is
// saved as <out_dir>/intact.json; with `intact_from` it is not run but read
// from <intact_from>/intact.json, which must have been made from the same
// specimen, joint height, gauge and schedule (bpm/scenarios/joint_intact.hpp).
json run_joint_compression(Model& m, const json& params, const std::string& out_dir,
                           const std::string& intact_from = "");

// Force against overlap (both branches) and shear force against shear
// displacement at one overlap on each branch, by calling the law (Fig. 8).
json joint_law_curve(const JointBilinearLaw& law, double r_min);

// Joint-law contacts of the model now: wall-ball positions in contact and in
// the second branch, for the contact maps of Fig. 10a.
json joint_contact_map(const Model& m);

}  // namespace bpm
