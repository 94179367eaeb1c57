// Contact laws. Each law is a small value type: a Params struct, built from
// physical values or JSON, and a pure force function of the contact geometry
// and the contact's history. The law table at the bottom maps names to laws.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <variant>

#include "bpm/lanes.hpp"
#include "bpm/params.hpp"

namespace bpm {

// What a law sees of one contact in one step (T = double), or of eight
// contacts at once (T = Lanes, see lanes.hpp).
template <class T>
struct ContactGeometryT {
  T overlap;      // m, r_i + r_j - distance (negative: a gap)
  T r_min;        // m, smaller radius of the pair
  T shear_rate;   // m/s, relative tangential velocity of j w.r.t. i at the contact point
  double dt;      // s
};

// The contact's history, carried from step to step; M is bool or LaneMask.
template <class T, class M>
struct ContactHistoryT {
  T shear_force;  // N
  M bonded;
};

template <class T, class M>
struct ContactResponseT {
  T normal_force;  // N, positive in compression (pushes i and j apart)
  ContactHistoryT<T, M> next;
};

using ContactGeometry = ContactGeometryT<double>;
using ContactHistory = ContactHistoryT<double, bool>;
using ContactResponse = ContactResponseT<double, bool>;

// PFC2D linear contact with an optional contact bond (Itasca PFC2D manual;
// Potyondy & Cundall 2004, Sect. 2.1; Resende et al. 2010, Sect. 2.1):
//   Fn = kn * U                 (U = overlap; tension only while bonded)
//   Fs <- Fs + ks * Vs * dt     (incremental, Vs = tangential relative velocity)
//   |Fs| <= mu * Fn             (Coulomb slip, unbonded contacts only)
// A bond breaks when the tension exceeds bond_normal_strength or |Fs| exceeds
// bond_shear_strength; it never re-forms.
struct LinearBondedLaw {
  struct Params {
    double kn;                    // N/m
    double ks;                    // N/m
    double friction;              // 1
    double bond_normal_strength;  // N
    double bond_shear_strength;   // N
    static Params from_json(const json& j);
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
    const T fs = bonded ? trial : slid;
    return {active ? fn : T{}, {active ? fs : T{}, bonded}};
  }
  double max_normal_stiffness() const { return p.kn; }
  double max_shear_stiffness() const { return p.ks; }
};

// Bilinear stiffening joint law between balls of opposite joint walls
// (Resende et al. 2010, Sect. 2.5, Fig. 8). With U* = d_radius * r_min:
//   Fn = d_ki*kn*U                          for 0 < U <= U*
//   Fn = d_ki*kn*U* + d_kf*kn*(U - U*)      for U > U*      (continuous)
// The shear stiffness is d_ki*ks or d_kf*ks on the same branch, the shear
// force is incremental and limited by Mohr-Coulomb |Fs| <= mu*Fn. No tension.
struct JointBilinearLaw {
  struct Params {
    double kn;        // N/m, rock contact normal stiffness
    double ks;        // N/m, rock contact shear stiffness
    double d_ki;      // 1, initial stiffness fraction, in (0, 1]
    double d_kf;      // 1, final stiffness fraction, in (0, 1]
    double d_radius;  // 1, hardening overlap as a fraction of r_min, >= 0
    double friction;  // 1
    static Params from_json(const json& j);
  };
  Params p;

  bool second_branch(const ContactGeometry& g) const {
    return g.overlap > p.d_radius * g.r_min;
  }
  ContactResponse force(const ContactGeometry& g, ContactHistory h) const {
    if (g.overlap <= 0.0) return {0.0, {0.0, false}};
    const double u_star = p.d_radius * g.r_min;
    const bool hard = g.overlap > u_star;
    const double fn = hard ? p.kn * (p.d_ki * u_star + p.d_kf * (g.overlap - u_star))
                           : p.kn * p.d_ki * g.overlap;
    const double ks = p.ks * (hard ? p.d_kf : p.d_ki);
    const double limit = p.friction * fn;
    const double fs = std::clamp(h.shear_force + ks * g.shear_rate * g.dt, -limit, limit);
    return {fn, {fs, false}};
  }
  double max_normal_stiffness() const { return p.kn * std::max(p.d_ki, p.d_kf); }
  double max_shear_stiffness() const { return p.ks * std::max(p.d_ki, p.d_kf); }
};

using ContactLaw = std::variant<LinearBondedLaw, JointBilinearLaw>;

// The single table from names to laws.
struct LawEntry {
  const char* name;
  ContactLaw (*from_json)(const json&);
};
extern const std::array<LawEntry, 2> kLawTable;
ContactLaw make_law(const std::string& name, const json& params);
std::string law_name(const ContactLaw& law);
json law_to_json(const ContactLaw& law);

}  // namespace bpm
