// Boundary conditions on strips of balls (Resende et al. 2010, Sect. 2.2, 2.9).
//
// A stress sigma becomes a force on each ball of a strip (Eq. 4-7):
//   F = bf_depth * sigma * 2 r_ball * t,   bf_depth = l_bound / (2 r_mean nb_bound)
// The Lysmer-Kuhlemeyer viscous boundary (Eq. 11-13) adds dashpots
//   F = -bf_depth * rho * c * v * 2 r_ball * t
// with c = c_p for the component normal to the strip and c_s for the other;
// rho is the continuum density and the strip's balls get half their density.
// A dynamic stress applied on an absorbing strip is doubled, because half of
// it is absorbed (Sect. 2.9).
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bpm/core/model.hpp"

namespace bpm {

enum Dof : std::uint8_t { kDofX = 1, kDofY = 2, kDofRot = 4 };

// Value at time t (s). The step calls it from its threads (each band's
// boundary balls move inside the sweep), so it must not change any state.
using History = std::function<double(double)>;

struct Absorbing {
  int normal_axis;  // 0: strip normal along x (side strip), 1: along y (top/bottom)
  double rho;       // kg/m^3, continuum density
  double c_p, c_s;  // m/s
};

struct BoundaryCondition {
  std::string group;
  std::uint8_t fixed = 0;               // Dof bits held at zero velocity
  History velocity_x, velocity_y;       // prescribed velocity histories (m/s)
  double stress_x = 0.0, stress_y = 0.0;  // Pa, static stress applied as ball forces
  History dynamic_stress_y;             // Pa, time-varying stress (doubled if absorbing)
  std::optional<Absorbing> absorbing;
  double bf_depth = 1.0;                // Eq. 5, see strip_bf_depth
};

// Eq. 5: bf_depth = l_bound / (2 r_mean nb_bound), r_mean over the model.
double strip_bf_depth(const Model& m, const std::string& group, double l_bound);

// One ball under boundary control, with everything the step needs.
struct BoundaryBall {
  std::uint32_t index;
  std::uint8_t fixed = 0, prescribed = 0;  // Dof bits
  int history_x = -1, history_y = -1;      // index into histories
  int dynamic_y = -1;                      // index into dynamic stresses
  double dynamic_scale = 0.0;              // N/Pa: bf_depth*2r*t (doubled if absorbing)
  double load_x = 0.0, load_y = 0.0;       // N
  double damp_x = 0.0, damp_y = 0.0;       // N*s/m
};

struct BoundarySet {
  std::vector<BoundaryBall> balls;
  std::vector<History> histories;
  std::vector<History> dynamic_stresses;
  std::vector<std::uint8_t> is_boundary;  // per particle
};

// Expands the conditions into per-ball records. Halves the density of balls
// on absorbing strips. A ball in several strips combines their conditions.
BoundarySet build_boundaries(Model& m, const std::vector<BoundaryCondition>& conditions);

}  // namespace bpm
