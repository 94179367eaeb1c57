// The explicit time integrator: central differences as in PFC2D, for
// translation and rotation, with optional local damping.
//
// One step, in order:
//   1. neighbours  - refresh the persistent contact list when balls moved
//                    more than half the skin since the last search;
//   2. forces      - contact forces from the laws, summed per ball;
//   3. boundaries  - loads, dashpots, prescribed and fixed velocities;
//   4. integrate   - v(t+dt/2) = v(t-dt/2) + F dt / m,  x(t+dt) = x(t) + v dt.
// Steps 2 to 4 are fused and swept in bands of particles, so the data of a
// band stays in cache between them; this gives the same result as doing
// them one after the other (see stepper.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "bpm/boundary.hpp"
#include "bpm/model.hpp"

namespace bpm {

namespace detail {
struct BandLayout;  // how the sweep orders and groups the contacts (src/sweep/band_layout.hpp)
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
  Model& model() { return m_; }
  const BoundarySet& boundaries() const { return b_; }
  // Re-derives the layout after the contact list was changed from outside.
  void contacts_changed();

 private:
  void update_neighbours();
  void compute_forces_and_advance();
  // returns the steering sums of those balls' free dofs (zeros unless steered)
  std::array<double, 3> advance_boundary_balls(std::size_t begin, std::size_t end);
  void steer_boundary_ball(std::size_t k, double fx, double fy, double mz);
  void add_steer_sums(const BoundaryBall& b, std::array<double, 3>& sums) const;
  void check_health();
  void layout();  // chunks, seams and rings after a contact update

  Model& m_;
  StepSettings s_;
  BoundarySet b_;
  double time_ = 0.0;
  long steps_ = 0;
  // neighbour bookkeeping
  std::vector<double> x_ref_, y_ref_;
  double skin_ = 0.0;
  // How contacts are ordered, grouped and summed (src/sweep/band_layout.hpp).
  std::unique_ptr<detail::BandLayout> layout_;
  std::vector<double> seam_force_;  // fx, fy, mi, mj per seam
  // Per band, whether all its contacts use law 0, a linear law.
  std::vector<std::uint8_t> band_linear_;
  // Per ball, the forces summed so far this step (N, N, N*m); zero between
  // steps. acc_ (fx, fy, m) points into acc_storage_ (src/sweep/accumulators.hpp).
  std::vector<double> acc_storage_;
  std::array<double*, 3> acc_{};
  // statistics of the last step, for static runs (sums per chunk)
  bool measure_ = false;
  mutable std::vector<std::uint8_t> held_;  // balls with a held x or y (built on first use)
  // Per band (+ end), its first boundary ball in b_.balls (sorted by ball).
  std::vector<std::size_t> band_boundary_begin_;
  std::vector<double> chunk_contact_force_;
  std::vector<std::uint32_t> chunk_contact_count_;
  bool steered_ = false;
  Steering steer_;
  std::vector<double> chunk_steer_;  // power, v2, f2 per chunk of the last steered step
  std::vector<double> steer_last_;   // fx, fy, m per boundary ball: its resultant of the step before
};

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
