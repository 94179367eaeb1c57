"""Contact forces of a bpmwave state, recomputed from what the state file stores.

A state stores each contact's shear force and bond flag (its history) but not its normal
force: that is a function of the geometry, evaluated by the contact law at every step. The
laws' parameters are in the state's own metadata (io.cpp writes law_to_json of every law), so
the normal force follows from the stored positions and radii exactly as the C++ kernel
(kernels/src/sweep/contact_kernel.hpp, kernels/include/bpm/laws/) evaluates it at the start of
the next step. docs/vtk_export.md states what that is and is not.
"""
import numpy as np


def geometry(balls, contacts):
    """Unit normals from i to j (nx, ny), overlaps u = r_i + r_j - d (m) and r_min (m)."""
    i, j = contacts["i"].astype(np.int64), contacts["j"].astype(np.int64)
    dx = balls["x"][j] - balls["x"][i]
    dy = balls["y"][j] - balls["y"][i]
    d = np.hypot(dx, dy)
    with np.errstate(divide="ignore", invalid="ignore"):
        nx, ny = np.where(d > 0, dx / d, 0.0), np.where(d > 0, dy / d, 0.0)
    r_i, r_j = balls["radius"][i], balls["radius"][j]
    return nx, ny, r_i + r_j - d, np.minimum(r_i, r_j)


def _linear_bonded(law, u, r_min, bonded):
    # Fn = kn U while touching or bonded (tension only through the bond), else no force
    active = (u > 0) | (bonded != 0)
    return np.where(active, law["kn_N_per_m"] * u, 0.0)


def _joint_bilinear(law, u, r_min, bonded):
    # d_ki kn U up to U* = d_radius r_min, then d_kf kn beyond it (continuous); no tension
    kn, u_star = law["kn_N_per_m"], law["d_radius"] * r_min
    soft = kn * law["d_ki"] * u
    hard = kn * (law["d_ki"] * u_star + law["d_kf"] * (u - u_star))
    return np.where(u <= 0, 0.0, np.where(u > u_star, hard, soft))


NORMAL_FORCE = {"linear_bonded": _linear_bonded, "joint_bilinear": _joint_bilinear}


def normal_force(laws, contacts, u, r_min):
    """N, positive in compression, for every contact by its own law."""
    fn = np.zeros(len(u))
    for index, law in enumerate(laws):
        sel = contacts["law"] == index
        if sel.any():
            fn[sel] = NORMAL_FORCE[law["law"]](law, u[sel], r_min[sel], contacts["bonded"][sel])
    return fn


def contact_forces(meta, balls, contacts):
    """(normal force per contact, N; resultant contact force per ball, (n, 2) N).

    The resultant is the sum of the contact forces only: walls, loads and the absorbing
    dashpots act through the boundary code and are not part of a state file.
    """
    nx, ny, u, r_min = geometry(balls, contacts)
    fn = normal_force(meta["laws"], contacts, u, r_min)
    fs = contacts["shear_force"]
    # force on i (contact_kernel.hpp): -fn n + fs t with t = (-ny, nx); j gets the opposite
    fx = -fn * nx - fs * ny
    fy = -fn * ny + fs * nx
    resultant = np.zeros((len(balls["x"]), 2))
    i, j = contacts["i"].astype(np.int64), contacts["j"].astype(np.int64)
    for axis, f in enumerate((fx, fy)):
        np.add.at(resultant[:, axis], i, f)
        np.add.at(resultant[:, axis], j, -f)
    return fn, resultant
