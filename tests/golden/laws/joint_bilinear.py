"""Golden table of joint_bilinear (Resende et al. 2010, Sect. 2.5, Fig. 8),
computed here from the formulas, independently of the C++ kernel.
With U* = d_radius*r_min:

    Fn = d_ki*kn*U                          0 < U <= U*
    Fn = d_ki*kn*U* + d_kf*kn*(U - U*)      U > U*       (continuous at U*)
    ks_eff = d_ki*ks or d_kf*ks on the same branch
    Fs = clamp(Fs + ks_eff*Vs*dt, -mu*Fn, mu*Fn)   (Mohr-Coulomb)
    no tension, no bond: U <= 0 gives zero force and zero shear history.
"""
from golden_common import DT, R_MIN, case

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


def table():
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
