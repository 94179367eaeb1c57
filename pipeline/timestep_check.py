"""The waves' timestep against each lattice's critical step, checked before any rule runs.

The kernel refuses a wave run whose dt exceeds the run's critical timestep: the smallest over
its balls of sqrt(m / sum(kn + ks)) and sqrt(I / sum ks r^2), where the absorbing top strip's
balls count at half mass and inertia (kernels/src/scenarios/wave.cpp, wave_critical_timestep).
A lattice's value follows from the config alone (docs/timestep.md); this module computes it
and refuses waves.dt_s above it, so that the study is not scheduled only to fail in its wave
jobs. A BPM's balls and contacts exist only after its genesis: its packing job receives
waves.dt_s as wave_dt_s and refuses it there, before any wave job runs.
"""
import math

# springs of an interior ball, and of a ball of the top row (which has no row above it)
SPRINGS = {"rectangular": (4, 3), "hexagonal": (6, 4)}
ROW_SPACING = {"rectangular": 2.0, "hexagonal": math.sqrt(3.0)}  # in radii


def lattice_wave_critical_timestep(kind, radius_m, kn_N_per_m, ks_N_per_m, rho_kg_m3,
                                   strip_depth_m):
    """Critical timestep (s) of a wave run in a lattice: the stiffest ball per unit mass."""
    mass = rho_kg_m3 * math.pi * radius_m ** 2  # kg per metre of thickness
    interior, top_row = SPRINGS[kind]
    # a ball is in the top strip when its top edge lies within strip_depth_m of the top; the
    # strip's balls run at half mass, which counts as twice their springs
    per_mass = [interior, 2 * top_row]
    if ROW_SPACING[kind] * radius_m < strip_depth_m:  # the second row is in the strip too
        per_mass.append(2 * interior)
    # translation: sum(kn + ks) / m; rotation: sum(ks r^2) / (m r^2 / 2) = 2 sum(ks) / m
    stiffness = max(kn_N_per_m + ks_N_per_m, 2.0 * ks_N_per_m)
    return math.sqrt(mass / (max(per_mass) * stiffness))


def _refuse_above(dt, dt_crit, where):
    if dt > dt_crit:
        raise ValueError(f"waves.dt_s = {dt} s exceeds the critical wave timestep of {where} "
                         f"(allowed range (0, {dt_crit:.6g}] s)")


def check_wave_timestep(config):
    """Refuse waves.dt_s above the critical step of any lattice the study runs waves in."""
    spec, dt = config["specimen"], config["waves"]["dt_s"]
    kn = spec["kn_N_per_m"]
    for case, pack in config["packings"].items():
        if not pack.get("enabled", True) or pack["kind"] not in SPRINGS:
            continue
        dt_crit = lattice_wave_critical_timestep(pack["kind"], spec["radius_m"], kn,
                                                 kn * pack["ks_over_kn"],
                                                 pack["rho_ball_kg_m3"], spec["strip_depth_m"])
        _refuse_above(dt, dt_crit, f"packings.{case} ({pack['kind']})")
    verification = config.get("verification", {})
    if verification.get("enabled") and "rectangular" in config["packings"]:
        # the verification columns: the rectangular packing's rock without shear springs; its
        # interface springs are checked by the packing job, which builds them
        rho = config["packings"]["rectangular"]["rho_ball_kg_m3"]
        dt_crit = lattice_wave_critical_timestep("rectangular", spec["radius_m"], kn, 0.0, rho,
                                                 spec["strip_depth_m"])
        _refuse_above(dt, dt_crit, "the verification columns (rectangular, ks = 0)")
