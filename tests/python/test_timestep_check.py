"""The config stage's critical wave timestep of a lattice (pipeline/timestep_check.py) against the
kernel's, and its edges. The kernel's value (the packing report's wave_critical_timestep_s) is the
minimum over the built lattice's balls with the absorbing top at half mass; the config stage's is
a formula of the config (docs/timestep.md). Both are a square root of a ratio of a few sums, so
they agree to round-off: 1e-12 relative fails any miscounted spring, mass or strip row."""
import json
import math
import subprocess

import pytest
import yaml

from conftest import REPO
import timestep_check

REAL_PACKING = REPO / "build" / "bin" / "packing"
ROUND_OFF = 1e-12
R, KN = 0.000665, 6.2e10


def kernel_value(tmp_path, kind, ks_over_kn, strip_depth_m, periodic):
    params = {"kind": kind, "width_m": 40 * R if periodic else 41.3 * R, "height_m": 60 * R,
              "radius_m": R, "kn_N_per_m": KN, "ks_N_per_m": ks_over_kn * KN,
              "rho_ball_kg_m3": 2977.0, "friction": 0.5, "bond_normal_strength_N": 1e30,
              "bond_shear_strength_N": 1e30, "strip_depth_m": strip_depth_m}
    if periodic:
        params["periodic_x"] = True
    (tmp_path / "p.json").write_text(json.dumps(params))
    subprocess.run([REAL_PACKING, "--params", "p.json", "--out", "s.bin", "--report", "r.json"],
                   cwd=tmp_path, check=True, capture_output=True)
    return json.loads((tmp_path / "r.json").read_text())["wave_critical_timestep_s"]


@pytest.mark.skipif(not REAL_PACKING.exists(), reason="build/bin/packing is absent")
@pytest.mark.parametrize("kind", ["rectangular", "hexagonal"])
@pytest.mark.parametrize("ks_over_kn", [0.0, 0.4, 1.0, 2.5])  # 2.5: rotation governs
@pytest.mark.parametrize("strip_depth_m, periodic", [(1e-3, False), (1.2e-3, False),
                                                     (3e-3, False), (1e-3, True)])
def test_formula_is_the_kernels_value(tmp_path, kind, ks_over_kn, strip_depth_m, periodic):
    got = timestep_check.lattice_wave_critical_timestep(kind, R, KN, ks_over_kn * KN, 2977.0,
                                                         strip_depth_m)
    assert got == pytest.approx(kernel_value(tmp_path, kind, ks_over_kn, strip_depth_m, periodic),
                                rel=ROUND_OFF)


def test_top_row_at_half_mass_governs_the_paper_hexagonal_lattice():
    """By hand: a top-row ball has 4 springs at half of m = rho pi r^2."""
    mass = 2977.0 * math.pi * R ** 2
    expected = math.sqrt(0.5 * mass / (4 * (KN + KN)))
    got = timestep_check.lattice_wave_critical_timestep("hexagonal", R, KN, KN, 2977.0, 1e-3)
    assert got == pytest.approx(expected, rel=ROUND_OFF)


PAPER = yaml.safe_load((REPO / "configs" / "paper.yaml").read_text())


def paper_with_dt(paper_config, dt):
    config = json.loads(json.dumps(paper_config))
    config["waves"]["dt_s"] = dt
    return config


def test_edges_just_inside_accepted_just_outside_refused():
    paper_config = PAPER
    dt_crit = min(timestep_check.lattice_wave_critical_timestep(
        p["kind"], paper_config["specimen"]["radius_m"], KN, KN * p["ks_over_kn"],
        p["rho_ball_kg_m3"], paper_config["specimen"]["strip_depth_m"])
        for p in paper_config["packings"].values() if p["kind"] != "bpm")
    timestep_check.check_wave_timestep(paper_with_dt(paper_config, dt_crit))
    with pytest.raises(ValueError, match="exceeds the critical wave timestep"):
        timestep_check.check_wave_timestep(paper_with_dt(paper_config, dt_crit * (1 + 1e-9)))
