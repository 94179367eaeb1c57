// The sweep: one step's contact forces and the free balls' advance, fused
// band by band (internal to the library; the algorithm is described in
// docs/step_loop.md). The Stepper calls it once a step and keeps the rest
// of the step: neighbours, time, boundaries and health checks.
//
// It owns the layout of the contacts (band_layout.hpp), kept in its own copy
// of the model's contact list, whose order it never changes (the copy is
// the model's ContactMirror, contact_store.hpp); the per-ball accumulators
// and the per-chunk statistics; and chooses each band's path
// (eight-lane groups, octet groups, or contact by contact through the law
// table) by the flag of the law its contacts use.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "bpm/core/model.hpp"
#include "bpm/core/stepper.hpp"
#include "accumulators.hpp"
#include "band_layout.hpp"

namespace bpm::detail {

// What one step asks of the sweep besides the model.
struct SweepStep {
  double dt = 0.0;             // s
  double alpha = 0.0;          // PFC local damping, 0 for dynamic runs
  bool measure = false;        // sum the contact forces (static runs)
  bool steered = false;        // FIRE steering (advance_band.hpp)
  Steering steer;
  const std::uint8_t* is_boundary = nullptr;  // per ball: the stepper moves it
};

// Moves the boundary balls [begin, end) of the stepper's sorted list, whose
// forces are complete once their band is computed; returns the steering sums
// (power, |v|^2, |F|^2) of their free degrees of freedom.
struct BoundaryStep {
  std::array<double, 3> (*advance)(void* owner, std::size_t begin, std::size_t end);
  void* owner;
};

class Sweep final : public ContactMirror {
 public:
  // Copies the model's contacts c in the sweep's order (band_layout.hpp) and
  // sizes the buffers. boundary_index: the boundary balls, ascending.
  void layout(const Contacts& c, const std::vector<ContactLaw>& laws, std::uint32_t n_balls,
              const std::vector<std::uint32_t>& boundary_index);
  // Every contact force of the step, each ball's resultant stored in p.fx,
  // p.fy and p.moment, and every ball advanced by dt. The histories it
  // updates are its copy's, until write_back.
  void forces_and_advance(Model& m, const SweepStep& s, BoundaryStep boundaries);
  // ContactMirror: the histories back into the model's order; a model's
  // list edited from outside, laid out again by the stepper before its next step.
  void write_back(Contacts& model_contacts) override;
  void edited() override { relayout_ = true; }
  const std::vector<std::uint32_t>* step_order() const override {
    return relayout_ ? nullptr : &L_.source;
  }
  bool needs_layout() const { return relayout_; }

  // Of the last step: mean |contact force| (N) when it measured, and, when
  // it was steered, steering sum `which` (0 power, 1 |v|^2, 2 |F|^2).
  double mean_contact_force() const;
  double steer_sum(int which) const;
  SweepPaths paths() const { return paths_; }

 private:
  BandLayout L_;
  Contacts c_;  // the model's contacts in the layout's order (L_.source)
  bool relayout_ = false;
  std::vector<double> seam_force_;  // fx, fy, mi, mj per seam
  // Per ball, the forces summed so far this step (N, N, N*m); zero between
  // steps. acc_ points into acc_storage_ (cache-line aligned, padded for the
  // last scatter window).
  std::vector<double> acc_storage_;
  Accumulators acc_{};
  // Per band (+ end), its first boundary ball in the stepper's sorted list.
  std::vector<std::size_t> band_boundary_begin_;
  std::vector<double> chunk_contact_force_;
  std::vector<std::uint32_t> chunk_contact_count_;
  std::vector<double> chunk_steer_;  // power, v2, f2 per chunk of the last steered step
  SweepPaths paths_;
};

}  // namespace bpm::detail
