#!/usr/bin/env python3
"""Generates the golden force tables tests/golden/<law>.json.

Each table is computed here, independently of the C++ kernel, from the
formulas written in the header comments of kernels/include/bpm/laws.hpp:

linear_bonded (PFC2D linear contact with a contact bond; Potyondy & Cundall
2004, Sect. 2.1; Resende et al. 2010, Sect. 2.1):
    Fn = kn * U                  tension (U < 0) only while bonded
    Fs <- Fs + ks * Vs * dt      incremental shear
    |Fs| <= mu * Fn              Coulomb slip, unbonded contacts only
    the bond breaks when the tension -Fn exceeds bond_normal_strength or the
    (trial) |Fs| exceeds bond_shear_strength; it never re-forms. A broken or
    unbonded contact that is not touching (U <= 0) carries no force.

joint_bilinear (Resende et al. 2010, Sect. 2.5, Fig. 8), U* = d_radius*r_min:
    Fn = d_ki*kn*U                          0 < U <= U*
    Fn = d_ki*kn*U* + d_kf*kn*(U - U*)      U > U*       (continuous at U*)
    ks_eff = d_ki*ks or d_kf*ks on the same branch
    Fs = clamp(Fs + ks_eff*Vs*dt, -mu*Fn, mu*Fn)   (Mohr-Coulomb)
    no tension, no bond: U <= 0 gives zero force and zero shear history.

The C++ evaluates the same formulas in IEEE double precision, but not always
in the same association order (e.g. kn*(d_ki*U* + ...) against
d_ki*kn*U* + ...), so values may differ in the last bits: the driver
compares with a relative tolerance of 1e-12.

Usage:  make_golden.py           write the tables next to this script
        make_golden.py --check   exit 1 if a written table is out of date
"""
import json
import math
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent

R_MIN = 6.65e-4  # m, the paper's ball radius
DT = 5e-8        # s


def linear_bonded(p, overlap, r_min, shear_rate, dt, fs_in, bonded_in):
    kn, ks, mu = p["kn_N_per_m"], p["ks_N_per_m"], p["friction"]
    sn, ss = p["bond_normal_strength_N"], p["bond_shear_strength_N"]
    fn = kn * overlap
    trial = fs_in + ks * shear_rate * dt
    bonded = bonded_in
    if bonded and (-fn > sn or abs(trial) > ss):
        bonded = False  # the bond breaks and never re-forms
    if not bonded and overlap <= 0.0:
        return 0.0, 0.0, False  # no tension without a bond, no contact
    if bonded:
        return fn, trial, True
    limit = mu * fn
    return fn, min(max(trial, -limit), limit), False


def joint_bilinear(p, overlap, r_min, shear_rate, dt, fs_in, bonded_in):
    kn, ks, mu = p["kn_N_per_m"], p["ks_N_per_m"], p["friction"]
    d_ki, d_kf, d_radius = p["d_ki"], p["d_kf"], p["d_radius"]
    if overlap <= 0.0:
        return 0.0, 0.0, False  # no tension, no bond
    u_star = d_radius * r_min
    if overlap <= u_star:
        fn = d_ki * kn * overlap
        ks_eff = d_ki * ks
    else:
        fn = d_ki * kn * u_star + d_kf * kn * (overlap - u_star)
        ks_eff = d_kf * ks
    limit = mu * fn
    trial = fs_in + ks_eff * shear_rate * dt
    return fn, min(max(trial, -limit), limit), False


def case(what, law, p, overlap, shear_rate=0.0, fs_in=0.0, bonded_in=False,
         r_min=R_MIN, dt=DT):
    fn, fs, bonded = law(p, overlap, r_min, shear_rate, dt, fs_in, bonded_in)
    return {"what": what, "overlap_m": overlap, "r_min_m": r_min,
            "shear_rate_m_s": shear_rate, "dt_s": dt, "shear_force_in_N": fs_in,
            "bonded_in": bonded_in, "normal_force_N": fn, "shear_force_N": fs,
            "bonded": bonded}


def linear_bonded_table():
    p = {"kn_N_per_m": 6.2e10, "ks_N_per_m": 2.48e10, "friction": 0.5,
         "bond_normal_strength_N": 1.0e4, "bond_shear_strength_N": 2.0e4}
    L = linear_bonded
    kn, ks = p["kn_N_per_m"], p["ks_N_per_m"]
    u_break = p["bond_normal_strength_N"] / kn  # tension at which the bond breaks
    # shear rate that carries Fs from 0 to a given force in one step
    rate = lambda force: force / (ks * DT)
    cases = [
        # compression
        case("compression, unbonded, no shear", L, p, 1e-7),
        case("compression, bonded, no shear", L, p, 1e-7, bonded_in=True),
        case("compression, large overlap", L, p, 2.5e-5),
        case("zero overlap, bonded: no force, stays bonded", L, p, 0.0, bonded_in=True),
        case("zero overlap, unbonded: not touching", L, p, 0.0, fs_in=3.0),
        # tension
        case("tension, bonded, below the normal strength", L, p, -1e-7, bonded_in=True),
        case("tension, bonded, just below the normal strength", L, p, -0.999 * u_break,
             bonded_in=True),
        case("gap, unbonded: no tension, shear history cleared", L, p, -1e-7, fs_in=50.0,
             shear_rate=0.1),
        case("tension, bonded, above the normal strength: bond breaks, no force", L, p,
             -1.001 * u_break, bonded_in=True, fs_in=100.0),
        case("tension, bonded, twice the normal strength: bond breaks", L, p, -2 * u_break,
             bonded_in=True),
        # incremental shear
        case("shear increment, unbonded, within the Coulomb limit", L, p, 1e-7, shear_rate=0.1),
        case("shear increment on a history, bonded", L, p, 1e-7, shear_rate=-0.2, fs_in=500.0,
             bonded_in=True),
        case("shear in tension, bonded (no Coulomb limit on bonds)", L, p, -1e-7,
             shear_rate=rate(1.5e4), bonded_in=True),
        case("shear above the Coulomb limit, bonded: no slip", L, p, 1e-7,
             shear_rate=rate(1.0e4), bonded_in=True),
        # Coulomb sliding of unbonded contacts
        case("sliding at the Coulomb limit, positive", L, p, 1e-7, shear_rate=rate(1.0e4)),
        case("sliding at the Coulomb limit, negative", L, p, 1e-7, shear_rate=-rate(1.0e4)),
        case("sliding from a history above the new limit", L, p, 5e-8, fs_in=3000.0),
        case("shear exactly at the Coulomb limit", L, p, 1e-7, shear_rate=rate(3100.0)),
        # bond breaking in shear
        case("bonded, |Fs| just below the shear strength", L, p, 1e-7,
             shear_rate=rate(1.999e4), bonded_in=True),
        case("bonded, |Fs| above the shear strength: breaks, then slides", L, p, 1e-7,
             shear_rate=rate(2.5e4), bonded_in=True),
        case("bonded, -Fs above the shear strength: breaks, then slides", L, p, 1e-7,
             fs_in=-1.9e4, shear_rate=-rate(2e3), bonded_in=True),
        case("bonded in tension, shear breaks the bond: no force", L, p, -1e-7,
             shear_rate=rate(2.5e4), bonded_in=True),
        case("broken bond does not re-form in tension", L, p, -1e-8, bonded_in=False),
    ]
    return {"law": "linear_bonded", "params": p, "cases": cases}


def joint_bilinear_table():
    # Fig. 8 of Resende et al. 2010: a soft first branch, a stiff second one
    p = {"kn_N_per_m": 6.2e10, "ks_N_per_m": 2.48e10, "d_ki": 0.1, "d_kf": 0.8,
         "d_radius": 0.05, "friction": 0.6}
    L = joint_bilinear
    u_star = p["d_radius"] * R_MIN
    ks = p["ks_N_per_m"]
    rate_i = lambda force: force / (p["d_ki"] * ks * DT)
    rate_f = lambda force: force / (p["d_kf"] * ks * DT)
    cases = [
        case("gap: no tension", L, p, -1e-7),
        case("gap with a history and a bond flag: cleared", L, p, -1e-7, fs_in=40.0,
             bonded_in=True, shear_rate=0.3),
        case("zero overlap: no force", L, p, 0.0, fs_in=10.0),
        case("first branch, small overlap", L, p, 1e-7),
        case("first branch, half of U*", L, p, 0.5 * u_star),
        case("switch point U = U* (first branch)", L, p, u_star),
        case("just above U* (second branch)", L, p, u_star * (1 + 1e-9)),
        case("second branch, 2 U*", L, p, 2 * u_star),
        case("second branch, 10 U*", L, p, 10 * u_star),
        case("other r_min moves U*: first branch", L, p, 0.9 * 0.05 * 3e-4, r_min=3e-4),
        case("other r_min moves U*: second branch", L, p, 1.1 * 0.05 * 3e-4, r_min=3e-4),
        case("bond flag is ignored in compression", L, p, 1e-7, bonded_in=True),
        # shear, first branch (ks*d_ki)
        case("shear, first branch, within the limit", L, p, 0.5 * u_star, shear_rate=0.05),
        case("shear, first branch, Mohr-Coulomb sliding", L, p, 0.5 * u_star,
             shear_rate=rate_i(1e5)),
        case("shear, first branch, negative sliding", L, p, 0.5 * u_star,
             shear_rate=-rate_i(1e5)),
        # shear, second branch (ks*d_kf)
        case("shear, second branch, within the limit", L, p, 2 * u_star, shear_rate=0.05,
             fs_in=-200.0),
        case("shear, second branch, Mohr-Coulomb sliding", L, p, 2 * u_star,
             shear_rate=rate_f(2e6)),
        case("history above a smaller new limit is clamped", L, p, 1e-7, fs_in=-5e4),
        case("switch point U = U*, shear with the first-branch stiffness", L, p, u_star,
             shear_rate=0.05),
    ]
    return {"law": "joint_bilinear", "params": p, "cases": cases}


TABLES = [linear_bonded_table, joint_bilinear_table]


def text_of(table):
    for c in table["cases"]:
        for key, v in c.items():
            if isinstance(v, float) and not math.isfinite(v):
                raise ValueError(f"{table['law']}: {key} = {v} is not finite")
    return json.dumps(table, indent=1) + "\n"


def main(argv):
    check = "--check" in argv
    stale = []
    for make in TABLES:
        table = make()
        path = HERE / f"{table['law']}.json"
        text = text_of(table)
        if check:
            if not path.exists() or path.read_text() != text:
                stale.append(path.name)
        else:
            path.write_text(text)
    if stale:
        print("out of date: " + ", ".join(stale) + " (run make_golden.py)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
