"""Golden table of linear_bonded, the PFC2D linear contact with a contact
bond (Potyondy & Cundall 2004, Sect. 2.1; Resende et al. 2010, Sect. 2.1),
computed here from the formulas, independently of the C++ kernel:

    Fn = kn * U                  tension (U < 0) only while bonded
    Fs <- Fs + ks * Vs * dt      incremental shear
    |Fs| <= mu * Fn              Coulomb slip, unbonded contacts only
    the bond breaks when the tension -Fn exceeds bond_normal_strength or the
    (trial) |Fs| exceeds bond_shear_strength; it never re-forms. A broken or
    unbonded contact that is not touching (U <= 0) carries no force.
"""
from golden_common import DT, case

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


def table():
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
