// Dynamic relaxation to static equilibrium (Resende et al. 2010, Sect. 2.8;
// PFC2D): density scaling with the timestep set to 1, and FIRE (fire.hpp)
// or PFC local damping to take the energy out (docs/static_solver.md).
//
// Density scaling gives every ball the mass m_i = dt^2 sum_c (kn + ks) (and
// the matching inertia), which makes dt = 1 its critical timestep. Contacts
// that form while relaxing add stiffness, so the masses are re-derived every
// `check_every` steps.
//
// Criterion: the run is in static equilibrium when the mean force ratio
//   R = mean_i |F_unbalanced,i| / mean_c |F_contact,c|
// (over the balls not held by a boundary, and over all contacts) falls below
// `ratio`, 1e-4 by default, at a check. PFC's usual "ratio" limit is 1e-5 to
// 1e-3 depending on the test; 1e-4 leaves a relative error of the boundary
// displacements well below 0.1 % in the uniaxial test (test_uniaxial.cpp).
#pragma once
#include <string>

#include "bpm/scenarios/fire.hpp"
#include "bpm/scenarios/load_predictor.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm {

// How the static stages dissipate: PFC local damping, or FIRE (fire.hpp),
// which steps undamped and steers the velocities (docs/static_solver.md).
enum class StaticSolver { kLocalDamping, kFire };

struct RelaxSettings {
  double ratio = 1e-4;      // 1, equilibrium when the mean force ratio is below it
  StaticSolver solver = StaticSolver::kFire;
  double damping = 0.7;     // PFC local damping alpha (local damping only)
  FireSettings fire;        // FIRE only
  long max_steps = 200000;  // a run that does not converge stops here (converged = false)
  long min_steps = 0;       // steps taken before the first check
  long check_every = 200;   // steps between checks of the ratio
  // N, 0 for none. When set, the ratio's denominator is the smaller of the
  // mean contact force and this force: the force per ball of the load step
  // being applied. Where the contacts carry large self-equilibrated forces (bonds
  // installed across gaps), a load change of a few percent of them leaves the
  // plain ratio below its limit before the specimen has moved at all
  // (docs/joint_static.md).
  double reference_force = 0.0;
  // Not owned; null for none. A displacement applied before the first step,
  // with the velocity that makes it that step's motion, so that the shear
  // springs take its tangential part; the first kick then starts from rest
  // (load_predictor.hpp, docs/static_solver.md#the-load-predictor).
  const Displacement* predicted = nullptr;
  // Whether a stage that loads in increments starts each one from its
  // LoadPredictor's guess (optional key "load_predictor", true by default).
  bool predict_load = true;
};

struct RelaxResult {
  long steps = 0;
  double ratio = 0.0;
  bool converged = false;
};

// The optional key "static_solver": "fire" or "local_damping"; `fallback`
// when it is absent.
StaticSolver static_solver_from_json(const json& j, StaticSolver fallback);
// The optional boolean key "load_predictor"; true when it is absent.
bool load_predictor_from_json(const json& j);

// Static settings for a Stepper: dt = 1, damping, no dt refusal.
StepSettings static_step_settings(double damping = 0.7);

// Relaxes the stepper's model in place. The stepper must use
// static_step_settings(); density scaling is applied here.
RelaxResult relax(Stepper& s, const RelaxSettings& r, const std::string& label = "relax");

}  // namespace bpm
