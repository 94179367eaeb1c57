"""Golden table of parallel_bond, PFC's parallel bond (Potyondy & Cundall
2004, Sect. 2.2) in 2D, computed here from the formulas, independently of the
C++ kernel. Disks have thickness t = 1 m; the bond is a rectangle of
half-width Rb = lambda * r_min across the contact:

    contact   Fn = kn*U (U > 0 only);  Fs = clamp(Fs + ks*Vs*dt, -mu*Fn, mu*Fn)
    bond      A = 2*Rb*t,  I = 2/3*Rb**3*t
              Fn_b += kn_b*A*Vn*dt;  Fs_b += ks_b*A*Vs*dt;  M_b -= kn_b*I*(w_j - w_i)*dt
              sigma = -Fn_b/A + |M_b|*Rb/I,  tau = |Fs_b|/A
              breaks (force and moment gone, never re-forms) when
              sigma >= sigma_c or tau >= tau_c
    applied   Fn + Fn_b, Fs + Fs_b, couple M_b on j
    energy    Fn^2/(2kn) + Fs^2/(2ks) + Fn_b^2/(2kn_b A) + Fs_b^2/(2ks_b A) + M_b^2/(2kn_b I)
"""
from golden_common import DT, R_MIN, case

T = 1.0  # m, disk thickness


def section(p, r_min):
    rb = p["bond_radius_multiplier"] * r_min
    return rb, 2 * rb * T, 2 / 3 * rb * rb * rb * T


def parallel_bond(p, overlap, r_min, shear_rate, dt, fs_in, bonded_in,
                  normal_rate_m_s=0.0, rotation_rate_rad_s=0.0, bond_in=(0.0, 0.0, 0.0),
                  regime=""):
    kn, ks, mu = p["kn_N_per_m"], p["ks_N_per_m"], p["friction"]
    fn = kn * overlap if overlap > 0 else 0.0
    fs = min(max(fs_in + ks * shear_rate * dt, -mu * fn), mu * fn) if overlap > 0 else 0.0
    bond, bonded = [0.0, 0.0, 0.0], bonded_in
    if bonded:
        rb, area, inertia = section(p, r_min)
        bond = [bond_in[0] + p["bond_kn_Pa_per_m"] * area * normal_rate_m_s * dt,
                bond_in[1] + p["bond_ks_Pa_per_m"] * area * shear_rate * dt,
                bond_in[2] - p["bond_kn_Pa_per_m"] * inertia * rotation_rate_rad_s * dt]
        sigma = -bond[0] / area + abs(bond[2]) * rb / inertia
        tau = abs(bond[1]) / area
        if sigma >= p["bond_tensile_strength_Pa"] or tau >= p["bond_shear_strength_Pa"]:
            bond, bonded = [0.0, 0.0, 0.0], False
    energy = fn ** 2 / (2 * kn) + (fs ** 2 / (2 * ks) if ks > 0 else 0.0)
    if bonded:
        rb, area, inertia = section(p, r_min)
        energy += (bond[0] ** 2 / (2 * p["bond_kn_Pa_per_m"] * area)
                   + bond[1] ** 2 / (2 * p["bond_ks_Pa_per_m"] * area)
                   + bond[2] ** 2 / (2 * p["bond_kn_Pa_per_m"] * inertia))
    return (fn + bond[0], fs, bonded,
            {"applied_shear_force_N": fs + bond[1], "moment_N_m": bond[2], "bond": bond,
             "stored_energy_J": energy})


REGIMES = ["contact only", "bond in compression", "bond in tension", "bond bending",
           "tensile break", "bending break", "shear break", "contact slip under a bond",
           "no re-forming"]


def table():
    # Potyondy & Cundall (2004), Table 1 scale: a stiff cement, strengths of ~100 MPa
    p = {"kn_N_per_m": 6.2e10, "ks_N_per_m": 2.48e10, "friction": 0.5,
         "bond_kn_Pa_per_m": 5.0e13, "bond_ks_Pa_per_m": 2.0e13, "bond_radius_multiplier": 1.0,
         "bond_tensile_strength_Pa": 1.0e8, "bond_shear_strength_Pa": 1.5e8}
    L = parallel_bond
    rb, area, inertia = section(p, R_MIN)
    kn_b, ks_b = p["bond_kn_Pa_per_m"], p["bond_ks_Pa_per_m"]
    sig_c, tau_c = p["bond_tensile_strength_Pa"], p["bond_shear_strength_Pa"]
    # rates that carry a bond quantity by a given amount in one step
    vn = lambda force: force / (kn_b * area * DT)
    vs = lambda force: force / (ks_b * area * DT)
    w = lambda moment: -moment / (kn_b * inertia * DT)

    def c(what, regime, overlap, **kw):
        return {**case(what, L, p, overlap, **kw), "regime": regime}

    bonded = dict(bonded_in=True)
    cases = [
        c("touching, unbonded", "contact only", 1e-7),
        c("gap, unbonded: nothing", "contact only", -1e-7, fs_in=20.0, shear_rate=0.1),
        c("sliding contact, unbonded", "contact only", 1e-7, shear_rate=1.0e4 / (2.48e10 * DT)),
        c("bond loaded in compression from zero", "bond in compression", 1e-7,
          normal_rate_m_s=vn(5e3), **bonded),
        c("bond compressed further on a history", "bond in compression", 2e-7,
          normal_rate_m_s=vn(1e3), bond_in=[4e3, 0.0, 0.0], **bonded),
        c("bond in tension, gap: contact carries nothing", "bond in tension", -1e-7,
          normal_rate_m_s=vn(-0.5 * sig_c * area), **bonded),
        c("bond in tension just below the strength", "bond in tension", -1e-7,
          bond_in=[-0.999 * sig_c * area, 0.0, 0.0], **bonded),
        c("bond bent, couple on j resists omega_j - omega_i", "bond bending", 1e-7,
          rotation_rate_rad_s=w(-0.2 * sig_c * inertia / rb), **bonded),
        c("bond bent the other way, with shear", "bond bending", 1e-7,
          rotation_rate_rad_s=w(0.3 * sig_c * inertia / rb), shear_rate=vs(2e3), **bonded),
        c("tension beyond the strength: breaks", "tensile break", -1e-7,
          bond_in=[-0.9 * sig_c * area, 0.0, 0.0], normal_rate_m_s=vn(-0.2 * sig_c * area),
          **bonded),
        c("tension exactly at the strength: breaks (>=)", "tensile break", -1e-7,
          bond_in=[-sig_c * area, 0.0, 0.0], **bonded),
        c("compression plus bending beyond the strength: breaks", "bending break", 1e-7,
          bond_in=[0.1 * sig_c * area, 0.0, 1.2 * sig_c * inertia / rb], **bonded),
        c("bending alone just below the strength", "bond bending", 1e-7,
          bond_in=[0.0, 0.0, -0.999 * sig_c * inertia / rb], **bonded),
        c("shear beyond the strength: breaks, contact slides", "shear break", 1e-7,
          bond_in=[0.0, 0.95 * tau_c * area, 0.0], shear_rate=vs(0.1 * tau_c * area),
          **bonded),
        c("negative shear beyond the strength: breaks", "shear break", 1e-7,
          bond_in=[0.0, -tau_c * area, 0.0], **bonded),
        c("bond holds while the contact slides", "contact slip under a bond", 1e-7,
          shear_rate=vs(0.5 * tau_c * area), **bonded),
        c("broken bond does not re-form", "no re-forming", -1e-8,
          normal_rate_m_s=vn(-1e3), bond_in=[0.0, 0.0, 0.0]),
        c("other r_min: smaller section, same force breaks it", "tensile break", -1e-7,
          bond_in=[-0.6 * sig_c * area, 0.0, 0.0], r_min=0.5 * R_MIN, **bonded),
    ]
    return {"law": "parallel_bond", "params": p, "regimes": REGIMES, "cases": cases}
