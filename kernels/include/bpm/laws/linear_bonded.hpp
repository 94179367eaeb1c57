// PFC2D linear contact with an optional contact bond (Itasca PFC2D manual;
// Potyondy & Cundall 2004, Sect. 2.1; Resende et al. 2010, Sect. 2.1):
//   Fn = kn * U                 (U = overlap; tension only while bonded)
//   Fs <- Fs + ks * Vs * dt     (incremental, Vs = tangential relative velocity)
//   |Fs| <= mu * Fn             (Coulomb slip, unbonded contacts only)
// A bond breaks when the tension exceeds bond_normal_strength or |Fs| exceeds
// bond_shear_strength; it never re-forms. See docs/contact_laws.md#linear-bonded.
#pragma once
#include "bpm/laws/contact.hpp"

namespace bpm {

struct LinearBondedLaw {
  static constexpr const char* kName = "linear_bonded";
  static constexpr bool kLanePaths = true;  // branch-free: compiles for Lanes
  static constexpr bool kCarriesBond = false;

  struct Params {
    double kn;                    // N/m
    double ks;                    // N/m
    double friction;              // 1
    double bond_normal_strength;  // N
    double bond_shear_strength;   // N
    static constexpr std::array<const char*, 5> kKeys = {
        "kn_N_per_m", "ks_N_per_m", "friction", "bond_normal_strength_N", "bond_shear_strength_N"};
    static Params from_json(const json& j) {
      return {require_positive(j, "kn_N_per_m", 1e15), require_number(j, "ks_N_per_m", 0.0, 1e15),
              require_number(j, "friction", 0.0, 10.0),
              require_number(j, "bond_normal_strength_N", 0.0),
              require_number(j, "bond_shear_strength_N", 0.0)};
    }
    json to_json() const {
      return {{"kn_N_per_m", kn}, {"ks_N_per_m", ks}, {"friction", friction},
              {"bond_normal_strength_N", bond_normal_strength},
              {"bond_shear_strength_N", bond_shear_strength}};
    }
  };
  Params p;

  // For one contact (T = double, M = bool) or eight (Lanes, LaneMask); no
  // branches, so that both compile to straight-line code.
  template <class T, class M>
  ContactResponseT<T, M> force(const ContactGeometryT<T>& g, ContactHistoryT<T, M> h) const {
    const M touching = g.overlap > 0.0;
    const T fn = p.kn * g.overlap;
    const T trial = h.shear_force + p.ks * g.shear_rate * g.dt;
    // bitwise & and | on purpose: no short-circuit branches
    const M broken = (-fn > p.bond_normal_strength) | (lane_abs(trial) > p.bond_shear_strength);
    const M bonded = h.bonded & lane_not(broken);
    const M active = bonded | touching;
    const T limit = p.friction * fn;  // used only when touching, so >= 0
    const T slid = lane_max(-limit, lane_min(limit, trial));
    const T fs = active ? (bonded ? trial : slid) : T{};
    return {active ? fn : T{}, {fs, bonded}, fs};
  }
  // 1/2 Fn^2/kn while it carries force, + 1/2 Fs^2/ks.
  double stored_energy(const ContactGeometry& g, const ContactHistory& h) const {
    const double u = g.overlap;
    const double normal = (u > 0.0 || h.bonded) ? 0.5 * p.kn * u * u : 0.0;
    return normal + (p.ks > 0.0 ? 0.5 * h.shear_force * h.shear_force / p.ks : 0.0);
  }
  StiffnessBound stiffness(double /*r_min*/) const { return {p.kn, p.ks}; }
};

}  // namespace bpm
