// PFC's parallel bond (Potyondy & Cundall 2004, Sect. 2.2), in 2D with disks
// of thickness t: a linear frictional contact in parallel with a bond of
// cement, a rectangle of half-width Rb = lambda * r_min across the contact.
//   contact:  Fn = kn U (U > 0 only), Fs <- Fs + ks Vs dt, |Fs| <= mu Fn
//   bond:     A = 2 Rb t,  I = 2/3 Rb^3 t
//             Fn_b <- Fn_b + kn_b A dU          (dU = normal_rate dt)
//             Fs_b <- Fs_b + ks_b A dUs         (dUs = shear_rate dt)
//             M_b  <- M_b  - kn_b I dtheta      (dtheta = (omega_j - omega_i) dt; couple on j)
//             sigma_max = -Fn_b / A + |M_b| Rb / I,   tau_max = |Fs_b| / A
//             the bond breaks, and its force and moment vanish, when
//             sigma_max >= sigma_c or tau_max >= tau_c; it never re-forms.
// The contact carries Fn + Fn_b, Fs + Fs_b and the couple M_b. A bond forms
// with zero force (the genesis bonds contacts where they are). History:
// shear_force = the contact's Fs, bond = {Fn_b, Fs_b, M_b}.
// See docs/contact_laws.md#parallel-bond.
#pragma once
#include <algorithm>
#include <cmath>

#include "bpm/laws/contact.hpp"

namespace bpm {

struct ParallelBondLaw {
  static constexpr const char* kName = "parallel_bond";
  static constexpr bool kLanePaths = false;  // contact by contact
  static constexpr bool kCarriesBond = true;

  struct Params {
    double kn;                 // N/m, contact normal stiffness
    double ks;                 // N/m, contact shear stiffness
    double friction;           // 1
    double bond_kn;            // Pa/m, bond normal stiffness per unit area
    double bond_ks;            // Pa/m, bond shear stiffness per unit area
    double radius_multiplier;  // 1, lambda: Rb = lambda * r_min
    double tensile_strength;   // Pa, sigma_c
    double shear_strength;     // Pa, tau_c
    static constexpr std::array<const char*, 8> kKeys = {
        "kn_N_per_m",          "ks_N_per_m",          "friction",
        "bond_kn_Pa_per_m",    "bond_ks_Pa_per_m",    "bond_radius_multiplier",
        "bond_tensile_strength_Pa", "bond_shear_strength_Pa"};
    static Params from_json(const json& j) {
      return {require_positive(j, "kn_N_per_m", 1e15),
              require_number(j, "ks_N_per_m", 0.0, 1e15),
              require_number(j, "friction", 0.0, 10.0),
              require_number(j, "bond_kn_Pa_per_m", 0.0, 1e20),
              require_number(j, "bond_ks_Pa_per_m", 0.0, 1e20),
              require_positive(j, "bond_radius_multiplier", 1.0),
              require_number(j, "bond_tensile_strength_Pa", 0.0),
              require_number(j, "bond_shear_strength_Pa", 0.0)};
    }
    json to_json() const {
      return {{"kn_N_per_m", kn},
              {"ks_N_per_m", ks},
              {"friction", friction},
              {"bond_kn_Pa_per_m", bond_kn},
              {"bond_ks_Pa_per_m", bond_ks},
              {"bond_radius_multiplier", radius_multiplier},
              {"bond_tensile_strength_Pa", tensile_strength},
              {"bond_shear_strength_Pa", shear_strength}};
    }
  };
  Params p;

  struct Section {  // the bond's cross-section
    double half_width, area, inertia;  // m, m^2, m^4
  };
  Section section(double r_min) const {
    const double rb = p.radius_multiplier * r_min;
    return {rb, 2.0 * rb * kThickness, 2.0 / 3.0 * rb * rb * rb * kThickness};
  }

  ContactResponse force(const ContactGeometry& g, ContactHistory h) const {
    // the linear frictional contact, no tension
    const bool touching = g.overlap > 0.0;
    const double fn = touching ? p.kn * g.overlap : 0.0;
    const double limit = p.friction * fn;
    const double fs = touching ? std::clamp(h.shear_force + p.ks * g.shear_rate * g.dt, -limit, limit)
                               : 0.0;
    // the bond, incremental from where it formed
    std::array<double, kBondSlots> b{};
    bool bonded = h.bonded;
    if (bonded) {
      const Section s = section(g.r_min);
      b[0] = h.bond[0] + p.bond_kn * s.area * g.normal_rate * g.dt;
      b[1] = h.bond[1] + p.bond_ks * s.area * g.shear_rate * g.dt;
      b[2] = h.bond[2] - p.bond_kn * s.inertia * g.rotation_rate * g.dt;
      const double sigma = -b[0] / s.area + std::abs(b[2]) * s.half_width / s.inertia;
      const double tau = std::abs(b[1]) / s.area;
      if (sigma >= p.tensile_strength || tau >= p.shear_strength) {
        bonded = false;
        b = {};
      }
    }
    return {fn + b[0], {fs, bonded, b}, fs + b[1], b[2]};
  }

  // Contact springs, 1/2 Fn^2/kn + 1/2 Fs^2/ks, and the bond's,
  // 1/2 Fn_b^2/(kn_b A) + 1/2 Fs_b^2/(ks_b A) + 1/2 M_b^2/(kn_b I).
  double stored_energy(const ContactGeometry& g, const ContactHistory& h) const {
    auto half_square_over = [](double f, double k) { return k > 0.0 ? 0.5 * f * f / k : 0.0; };
    const double fn = g.overlap > 0.0 ? p.kn * g.overlap : 0.0;
    double e = half_square_over(fn, p.kn) + half_square_over(h.shear_force, p.ks);
    if (h.bonded) {
      const Section s = section(g.r_min);
      e += half_square_over(h.bond[0], p.bond_kn * s.area) +
           half_square_over(h.bond[1], p.bond_ks * s.area) +
           half_square_over(h.bond[2], p.bond_kn * s.inertia);
    }
    return e;
  }
  StiffnessBound stiffness(double r_min) const {
    const Section s = section(r_min);
    return {p.kn + p.bond_kn * s.area, p.ks + p.bond_ks * s.area, p.bond_kn * s.inertia};
  }
};

}  // namespace bpm
