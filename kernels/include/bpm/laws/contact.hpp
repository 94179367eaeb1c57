// What every contact law sees and returns, for one contact (T = double, M =
// bool) or for eight at once (T = Lanes, M = LaneMask; see lanes.hpp).
//
// A law is a value type with
//   struct Params { ...; static Params from_json(const json&); json to_json() const; };
//   static constexpr const char* kName;        its name in configs and state files
//   static constexpr bool kLanePaths;          whether the eight-lane paths may run it
//   static constexpr bool kCarriesBond;        whether it uses ContactHistory::bond, the
//                                              geometry's rates and the moment
//   force(geometry, history) -> response       pure: no state but its arguments
//   stored_energy(geometry, history) -> J      energy held by the contact's springs
//   stiffness(r_min) -> StiffnessBound         upper bounds, for the critical timestep
// and is listed once in the registry (bpm/core/laws.hpp). See docs/contact_laws.md.
#pragma once
#include <array>

#include "bpm/core/lanes.hpp"
#include "bpm/core/params.hpp"
#include "bpm/core/state.hpp"  // kBondSlots

namespace bpm {

template <class T>
struct ContactGeometryT {
  T overlap;          // m, r_i + r_j - distance (negative: a gap)
  T r_min;            // m, smaller radius of the pair
  T shear_rate;       // m/s, relative tangential velocity of j w.r.t. i at the contact point
  double dt;          // s
  T normal_rate{};    // m/s, rate of increase of the overlap (kCarriesBond laws only)
  T rotation_rate{};  // rad/s, omega_j - omega_i (kCarriesBond laws only)
};

// The contact's history, carried from step to step.
template <class T, class M>
struct ContactHistoryT {
  T shear_force;  // N, the law's own shear history (for the linear laws, the shear force)
  M bonded;
  std::array<T, kBondSlots> bond{};  // law-defined; zero when a contact forms
};

template <class T, class M>
struct ContactResponseT {
  T normal_force;  // N, positive in compression (pushes i and j apart)
  ContactHistoryT<T, M> next;
  T shear_force;   // N, applied, on i along t = (-ny, nx)
  T moment{};      // N*m, couple on j (i gets -moment); kCarriesBond laws only
};

using ContactGeometry = ContactGeometryT<double>;
using ContactHistory = ContactHistoryT<double, bool>;
using ContactResponse = ContactResponseT<double, bool>;

// Per-contact stiffness bounds (N/m, N/m, N*m/rad): the critical timestep
// sums kn + ks per ball for translation, ks r^2 + rotation for rotation.
struct StiffnessBound {
  double normal, shear, rotation = 0.0;
};

}  // namespace bpm
