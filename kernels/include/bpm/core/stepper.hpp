// The explicit time integrator: central differences as in PFC2D, for
// translation and rotation, with optional local damping or FIRE steering.
//
// One step, in order (docs/step_loop.md#the-algorithm):
//   1. neighbours  - refresh the persistent contact list when balls moved
//                    more than a quarter of the skin since the last search;
//   2. forces      - contact forces from the laws, summed per ball;
//   3. boundaries  - loads, dashpots, prescribed and fixed velocities;
//   4. integrate   - v(t+dt/2) = v(t-dt/2) + F dt / m,  x(t+dt) = x(t) + v dt;
//   5. health      - NaN and runaway checks, every check_every steps.
// Steps 2 to 4 are one call of the sweep (src/sweep/sweep.hpp), which moves
// band after band of particles while their data is in cache; this gives the
// same result as doing them one after the other (docs/step_loop.md#the-sweep).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "bpm/core/boundary.hpp"
#include "bpm/core/model.hpp"

namespace bpm {

namespace detail {
class Sweep;  // the step's contact forces and advance (src/sweep/sweep.hpp)
}  // namespace detail

struct StepSettings {
  double dt;                        // s
  double local_damping = 0.0;       // PFC alpha, 0 for dynamic runs
  double skin = 0.0;                // m, neighbour-search margin (0: 0.1 r_min)
  double max_kinetic_energy = kInf; // J, a run above it is stopped as runaway
  int check_every = 500;            // steps between NaN / energy checks
  bool refuse_unstable_dt = true;   // dynamic runs: refuse dt > dt_crit
};

// FIRE's steering of the velocities (fire.hpp): before its kick, each free
// ball's velocity becomes keep v + push F_last (F_last its resultant of the
// step before; rotations omega r mixed with M / r).
struct Steering {
  double keep = 1.0, push = 0.0;  // 1, (m/s)/N
};

// How many contacts the last layout put on each path of the sweep
// (docs/step_loop.md#the-paths): a count, for tests and benchmarks.
struct SweepPaths {
  std::size_t octet = 0;    // in octet groups, the i sides summed in registers
  std::size_t grouped = 0;  // eight at a time, from windows or gathers
  std::size_t single = 0;   // one by one through the law table, seams included
};

// Thrown when a run must stop: unstable dt, NaN, runaway energy.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Stepper {
 public:
  Stepper(Model& model, StepSettings settings, BoundarySet boundaries);
  ~Stepper();
  Stepper(Stepper&&) noexcept;

  void step();
  void run(long n_steps) { for (long k = 0; k < n_steps; ++k) step(); }

  double time() const { return time_; }       // s, t of the positions
  long steps() const { return steps_; }
  double dt() const { return s_.dt; }
  // Mean |unbalanced force| over mean |contact force| of the last step:
  // the static equilibrium measure (PFC's "mean force ratio").
  double mean_force_ratio() const;
  // Its two parts, N: mean |unbalanced force| over the balls not held by a
  // boundary, and mean |contact force| over the contacts.
  double mean_unbalanced_force() const;
  double mean_contact_force() const;
  // Static runs ask for it before stepping: sums the contact forces, which
  // dynamic runs skip (every ball's unbalanced force is always stored).
  void measure_forces(bool on) { measure_ = on; }
  void set_damping(double alpha) { s_.local_damping = alpha; }
  void set_dt(double dt) { s_.dt = dt; }
  // Steered steps (static FIRE runs only): the mix of the next step, and
  // what FIRE decides by, summed over the free degrees of freedom in the
  // last step: the power F.v at the time of the forces (W), |v|^2 and |F|^2,
  // rotations with the radius as lever. Dynamic runs never steer.
  void steer(Steering mix);
  void stop_steering() { steered_ = false; }
  double steer_power() const;
  double steer_speed_squared() const;
  double steer_force_squared() const;
  // The model it runs on; its contacts edited from outside
  // (Model::edit_contacts) are laid out again before the next step.
  Model& model() { return m_; }
  const BoundarySet& boundaries() const { return b_; }
  SweepPaths sweep_paths() const;

 private:
  void update_neighbours();
  void compute_forces_and_advance();
  // returns the steering sums of those balls' free dofs (zeros unless steered)
  std::array<double, 3> advance_boundary_balls(std::size_t begin, std::size_t end);
  static std::array<double, 3> advance_boundary_balls_of(void* self, std::size_t begin,
                                                         std::size_t end);
  void steer_boundary_ball(std::size_t k, double fx, double fy, double mz);
  void add_steer_sums(const BoundaryBall& b, std::array<double, 3>& sums) const;
  void check_health();
  void layout();  // the sweep's order of the contacts, after a contact update
  void lay_out_contacts();  // the sweep's copy of the model's contacts, laid out

  Model& m_;
  StepSettings s_;
  BoundarySet b_;
  double time_ = 0.0;
  long steps_ = 0;
  // neighbour bookkeeping
  std::vector<double> x_ref_, y_ref_;
  double skin_ = 0.0;
  // The contact forces and the free balls' advance, with its own buffers and
  // its own copy of the contacts; the model's list keeps its order
  // (bpm/core/contact_store.hpp, docs/step_loop.md#determinism).
  std::unique_ptr<detail::Sweep> sweep_;
  // statistics of the last step, for static runs
  bool measure_ = false;
  mutable std::vector<std::uint8_t> held_;  // balls with a held x or y (built on first use)
  bool steered_ = false;
  Steering steer_;
  std::vector<double> steer_last_;   // fx, fy, m per boundary ball: its resultant of the step before
};

// The order in which a step sums m's contacts (indices into m.contacts()):
// the running stepper's, or the one a stepper would lay them out in now.
// Sums over the contacts taken in it keep the bits they had when the sweep's
// order was the list's own (docs/step_loop.md#the-models-order-is-its-own).
std::vector<std::uint32_t> step_contact_order(const Model& m);

// The forces at a model's present positions under `conditions`: a copy of it
// after one step of vanishing dt, which keeps that step's shear increments
// and motion out of them. Its fx, fy and moment are each ball's contact
// forces and loads (on a held ball, what the hold cancels).
struct ForcesNow {
  Model model;
  BoundarySet boundaries;
};
ForcesNow forces_now(const Model& m, const std::vector<BoundaryCondition>& conditions);

}  // namespace bpm
