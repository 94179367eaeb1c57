// Bilinear stiffening joint law between balls of opposite joint walls
// (Resende et al. 2010, Sect. 2.5, Fig. 8). With U* = d_radius * r_min:
//   Fn = d_ki*kn*U                          for 0 < U <= U*
//   Fn = d_ki*kn*U* + d_kf*kn*(U - U*)      for U > U*      (continuous)
// The shear stiffness is d_ki*ks or d_kf*ks on the same branch, the shear
// force is incremental and limited by Mohr-Coulomb |Fs| <= mu*Fn. No tension.
// See docs/contact_laws.md#joint-bilinear.
#pragma once
#include <algorithm>

#include "bpm/laws/contact.hpp"

namespace bpm {

struct JointBilinearLaw {
  static constexpr const char* kName = "joint_bilinear";
  static constexpr bool kLanePaths = false;  // branches per contact
  static constexpr bool kCarriesBond = false;

  struct Params {
    double kn;        // N/m, rock contact normal stiffness
    double ks;        // N/m, rock contact shear stiffness
    double d_ki;      // 1, initial stiffness fraction, in (0, 1]
    double d_kf;      // 1, final stiffness fraction, in (0, 1]
    double d_radius;  // 1, hardening overlap as a fraction of r_min, >= 0
    double friction;  // 1
    static constexpr std::array<const char*, 6> kKeys = {"kn_N_per_m", "ks_N_per_m", "d_ki",
                                                         "d_kf", "d_radius", "friction"};
    static Params from_json(const json& j) {
      return {require_positive(j, "kn_N_per_m"), require_number(j, "ks_N_per_m", 0.0),
              require_positive(j, "d_ki", 1.0),  require_positive(j, "d_kf", 1.0),
              require_number(j, "d_radius", 0.0), require_number(j, "friction", 0.0)};
    }
    json to_json() const {
      return {{"kn_N_per_m", kn}, {"ks_N_per_m", ks},         {"d_ki", d_ki},
              {"d_kf", d_kf},     {"d_radius", d_radius},     {"friction", friction}};
    }
  };
  Params p;

  bool second_branch(const ContactGeometry& g) const {
    return g.overlap > p.d_radius * g.r_min;
  }
  ContactResponse force(const ContactGeometry& g, ContactHistory h) const {
    if (g.overlap <= 0.0) return {0.0, {0.0, false}, 0.0};
    const double u_star = p.d_radius * g.r_min;
    const bool hard = g.overlap > u_star;
    const double fn = hard ? p.kn * (p.d_ki * u_star + p.d_kf * (g.overlap - u_star))
                           : p.kn * p.d_ki * g.overlap;
    const double ks = p.ks * (hard ? p.d_kf : p.d_ki);
    const double limit = p.friction * fn;
    const double fs = std::clamp(h.shear_force + ks * g.shear_rate * g.dt, -limit, limit);
    return {fn, {fs, false}, fs};
  }
  // The area under the bilinear curve up to U, + 1/2 Fs^2 / ks of the branch.
  double stored_energy(const ContactGeometry& g, const ContactHistory& h) const {
    const double u = g.overlap;
    if (u <= 0.0) return 0.0;
    const double us = p.d_radius * g.r_min, ki = p.d_ki * p.kn, kf = p.d_kf * p.kn;
    const double normal = u <= us ? 0.5 * ki * u * u
                                  : 0.5 * ki * us * us + ki * us * (u - us) +
                                        0.5 * kf * (u - us) * (u - us);
    const double ks = p.ks * (second_branch(g) ? p.d_kf : p.d_ki);
    return normal + (ks > 0.0 ? 0.5 * h.shear_force * h.shear_force / ks : 0.0);
  }
  StiffnessBound stiffness(double /*r_min*/) const {
    return {p.kn * std::max(p.d_ki, p.d_kf), p.ks * std::max(p.d_ki, p.d_kf)};
  }
};

}  // namespace bpm
