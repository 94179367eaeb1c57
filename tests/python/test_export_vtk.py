"""pipeline/export_vtk.py: a tiny state of known forces, exported and read back with meshio."""
import json
import struct
import subprocess
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import pytest
import yaml

import bpm_state
from conftest import REPO, run_snakemake

TOOL = REPO / "pipeline" / "export_vtk.py"
REAL_PACKING = REPO / "build" / "bin" / "packing"
R = 1e-3
KN = 1e8
LAWS = [{"law": "linear_bonded", "kn_N_per_m": KN, "ks_N_per_m": 5e7, "friction": 0.5,
         "bond_normal_strength_N": 1e9, "bond_shear_strength_N": 1e9},
        {"law": "joint_bilinear", "kn_N_per_m": KN, "ks_N_per_m": 5e7, "d_ki": 0.5, "d_kf": 1.0,
         "d_radius": 0.01, "friction": 0.5}]


def tiny_state(path, shift=0.0, ids=(10, 11, 12, 13), radius0=R):
    """Four balls: 0-1 bonded in compression (U = 0.1 mm), 0-2 bonded in tension (a 0.1 mm
    gap), 1-3 a joint contact on the law's second branch (U = 0.05 mm, U* = 0.01 mm)."""
    meta = {"groups": ["bottom", "joint_top"], "laws": LAWS, "pair_rules": [],
            "model": {"kind": "test"}}
    balls = {"x": np.array([0.0, 1.9e-3, 0.0, 1.9e-3]) + shift,
             "y": np.array([0.0, 0.0, 2.1e-3, 1.95e-3]),
             "theta": np.zeros(4), "vx": np.array([1.0, 2.0, 3.0, 4.0]),
             "vy": np.array([-1.0, -2.0, -3.0, -4.0]), "omega": np.zeros(4),
             "radius": np.array([radius0, R, R, R]), "mass": np.full(4, 1e-2),
             "inertia": np.full(4, 1e-8), "groups": np.array([1, 0, 2, 3]),
             "id": np.array(ids)}
    contacts = {"i": np.array([0, 0, 1]), "j": np.array([1, 2, 3]),
                "shear_force": np.array([5.0, 0.0, -2.0]), "bonded": np.array([1, 1, 0]),
                "law": np.array([0, 0, 1])}
    bpm_state.write_state(path, meta, balls, contacts)
    return path


def export(*args):
    return subprocess.run([str(TOOL), *map(str, args)], capture_output=True, text=True)


def test_known_forces_and_fields(tmp_path):
    state = tiny_state(tmp_path / "s.bin")
    reference = tiny_state(tmp_path / "ref.bin", shift=-1e-4, ids=(13, 12, 11, 10))
    out = tmp_path / "s.vtu"
    result = export("--state", state, "--reference", reference, "--out", out)
    assert result.returncode == 0, result.stderr
    mesh = meshio.read(out)
    assert len(mesh.points) == 4
    blocks = {b.type: b.data for b in mesh.cells}
    assert len(blocks["vertex"]) == 4 and blocks["line"].tolist() == [[0, 1], [0, 2], [1, 3]]
    fn = mesh.cell_data["normal_force"][1]
    # kn U; kn x (-gap) through the bond; kn (d_ki U* + d_kf (U - U*))
    assert fn == pytest.approx([KN * 1e-4, -KN * 1e-4, KN * (0.5 * 1e-5 + 4e-5)], rel=1e-6)
    assert np.isnan(mesh.cell_data["normal_force"][0]).all()  # vertex cells are no contacts
    assert mesh.cell_data["shear_force"][1].tolist() == [5.0, 0.0, -2.0]
    assert mesh.cell_data["bonded"][1].tolist() == [1, 1, 0]
    assert mesh.cell_data["law"][1].tolist() == [0, 0, 1]
    pd = mesh.point_data
    assert pd["velocity"][:, :2].tolist() == [[1, -1], [2, -2], [3, -3], [4, -4]]
    assert pd["radius"].tolist() == [R] * 4
    assert pd["group_bottom"].tolist() == [1, 0, 0, 1]
    assert pd["group_joint_top"].tolist() == [0, 0, 1, 1]
    # ball 0: -1e4 N along x from ball 1 plus the shear 5 N along t = (0, 1); +1e4 N along y
    # from the bond to ball 2 pulling it up
    assert pd["force"][0] == pytest.approx([-1e4, 1e4 + 5.0, 0.0], rel=1e-6)
    assert pd["force"].sum(axis=0) == pytest.approx([0, 0, 0], abs=1e-6)  # action = reaction
    # the reference lists the ids in reverse order, shifted 0.1 mm to -x: ball 0 (id 10) is
    # matched with the reference's last ball, ball 1 (id 11) with its third
    assert pd["displacement"][0] == pytest.approx([0.0 - (1.9e-3 - 1e-4), 0.0 - 1.95e-3, 0.0])
    assert pd["displacement"][1] == pytest.approx([1.9e-3 - (0.0 - 1e-4), 0.0 - 2.1e-3, 0.0])


def test_series_writes_a_pvd_listing_every_state(tmp_path):
    states = [tiny_state(tmp_path / f"{s}MPa.bin", shift=1e-5 * k)
              for k, s in enumerate((5, 25))]
    pvd = tmp_path / "out" / "compress.pvd"
    result = export("--state", *states, "--time", 5, 25, "--series", pvd)
    assert result.returncode == 0, result.stderr
    rows = ET.parse(pvd).getroot().findall("./Collection/DataSet")
    assert [(r.get("timestep"), r.get("file")) for r in rows] == [
        ("5.0", "compress_5MPa.vtu"), ("25.0", "compress_25MPa.vtu")]
    second = meshio.read(pvd.parent / "compress_25MPa.vtu")
    assert second.points[0, 0] == pytest.approx(1e-5)
    assert not list(pvd.parent.glob(".tmp-*"))


def corrupt(path, offset, data):
    raw = bytearray(path.read_bytes())
    raw[offset:offset + len(data)] = data
    path.write_bytes(bytes(raw))


@pytest.mark.parametrize("damage, code, text", [
    (lambda p: corrupt(p, 8, struct.pack("<I", 2)), 4, "version = 2, allowed 1"),
    (lambda p: corrupt(p, 0, b"BPMTRACE"), 4, "magic = b'BPMTRACE'"),
    (lambda p: p.write_bytes(p.read_bytes()[:-3]), 4, "payload_bytes"),
    (lambda p: corrupt(p, len(p.read_bytes()) - 1, b"\x07"), 4, "checksum"),
    (lambda p: p.unlink(), 3, "cannot read"),
    (lambda p: tiny_state(p, radius0=float("nan")), 5, "radius[0] = nan, allowed a finite"),
    (lambda p: tiny_state(p, radius0=-1e-3), 5, "radius[0] = -0.001, allowed (0, inf)"),
])
def test_bad_state_is_one_line_with_its_exit_code(tmp_path, damage, code, text):
    state = tiny_state(tmp_path / "s.bin")
    damage(state)
    result = export("--state", state, "--out", tmp_path / "s.vtu")
    assert result.returncode == code, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and text in lines[0] and str(state) in lines[0], result.stderr
    assert not (tmp_path / "s.vtu").exists() and not list(tmp_path.glob(".tmp-*"))


def test_reference_without_the_ball_and_bad_arguments(tmp_path):
    state = tiny_state(tmp_path / "s.bin")
    reference = tiny_state(tmp_path / "ref.bin", ids=(10, 11, 12, 99))
    result = export("--state", state, "--reference", reference, "--out", tmp_path / "s.vtu")
    assert result.returncode == 6 and "id = 13 of ball 3" in result.stderr
    result = export("--state", state, state, "--time", 1, "--series", tmp_path / "s.pvd")
    assert result.returncode == 2 and "--time has 1 values" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


@pytest.mark.skipif(not REAL_PACKING.exists(), reason="build/bin/packing is absent")
def test_state_written_by_the_packing_executable(tmp_path):
    params = {"kind": "hexagonal", "width_m": 0.01, "height_m": 0.02, "radius_m": 5e-4,
              "kn_N_per_m": 1e8, "ks_N_per_m": 2.5e7, "rho_ball_kg_m3": 2700.0,
              "friction": 0.5, "bond_normal_strength_N": 1e9, "bond_shear_strength_N": 1e9,
              "strip_depth_m": 0.002}
    (tmp_path / "p.json").write_text(json.dumps(params))
    subprocess.run([REAL_PACKING, "--params", tmp_path / "p.json", "--out", tmp_path / "s.bin",
                    "--report", tmp_path / "r.json"], check=True, capture_output=True)
    report = json.loads((tmp_path / "r.json").read_text())
    result = export("--state", tmp_path / "s.bin", "--out", tmp_path / "s.vtu")
    assert result.returncode == 0, result.stderr
    mesh = meshio.read(tmp_path / "s.vtu")
    assert len(mesh.points) == report["n_particles"]
    assert len(mesh.cells[1].data) == report["n_contacts"]
    # an unloaded lattice: touching neighbours, no force anywhere
    assert np.abs(mesh.cell_data["normal_force"][1]).max() < 1e-6 * params["kn_N_per_m"] * 5e-4


def test_wave_snapshots_become_a_point_series(tmp_path):
    snap = {"t_s": 1e-5, "x_m": [0.001, 0.002], "y_m": [0.05, 0.051], "radius_m": [R, R],
            "vx_m_s": [0.1, 0.2], "vy_m_s": [0.3, 0.4]}
    path = tmp_path / "snapshots.json"
    path.write_text(json.dumps({"stress_Pa": 5e6, "snapshots": [snap, dict(snap, t_s=2e-5)]}))
    pvd = tmp_path / "vtk" / "waves_5MPa.pvd"
    result = export("--snapshots", path, "--series", pvd)
    assert result.returncode == 0, result.stderr
    rows = ET.parse(pvd).getroot().findall("./Collection/DataSet")
    assert [r.get("file") for r in rows] == ["waves_5MPa_000.vtu", "waves_5MPa_001.vtu"]
    assert [float(r.get("timestep")) for r in rows] == [1e-5, 2e-5]
    mesh = meshio.read(pvd.parent / "waves_5MPa_001.vtu")
    assert mesh.point_data["velocity"].tolist() == [[0.1, 0.3, 0.0], [0.2, 0.4, 0.0]]

    path.write_text(json.dumps({"snapshots": [dict(snap, vy_m_s=[0.3])]}))
    result = export("--snapshots", path, "--series", pvd)
    assert result.returncode == 7 and "snapshots[0].vy_m_s has 1 values" in result.stderr


def test_snakemake_target_is_on_request_only(tmp_path, write_yaml):
    from test_pipeline import planned_jobs
    fake = tmp_path / "bin"  # the plan only: executables that are never run
    fake.mkdir()
    for name in ("packing", "dynamic-inject", "extract-waves", "compress", "fit-ddt"):
        (fake / name).write_text("#!/bin/sh\nexit 1\n")
        (fake / name).chmod(0o755)
    bins = write_yaml("bins.yaml", {"bin_dir": str(fake)})
    quick = REPO / "configs" / "quick.yaml"
    plan = planned_jobs(run_snakemake(tmp_path, "-n", "--cores", "2", "export_vtk",
                                      "--configfile", quick, bins).stdout)
    stresses = len(yaml.safe_load(quick.read_text())["joint"]["stresses_Pa"])
    # the quick study's four packings (three lattices and the BPM) and the BPM's uniaxial state
    assert {k: v for k, v in plan.items() if k.startswith("vtk_")} == {
        "vtk_packing": 4, "vtk_uniaxial": 1, "vtk_joint_compress": 2, "vtk_joint_waves": stresses}
    default = planned_jobs(run_snakemake(tmp_path, "-n", "--cores", "2", "--configfile", quick,
                                         bins).stdout)
    assert not [k for k in default if k.startswith("vtk_") or k == "export_vtk"]


def test_force_chain_picture_draws_the_compressed_contacts(tmp_path):
    """pipeline/figures/force_chains.py reads the exported file and draws the contacts in
    compression only: the tiny state's 0-1 and 1-3, not 0-2, which is in tension."""
    sys_path = str(REPO / "pipeline" / "figures")
    import sys
    sys.path.insert(0, sys_path)
    try:
        import force_chains
    finally:
        sys.path.remove(sys_path)
    out = tmp_path / "s.vtu"
    assert export("--state", tiny_state(tmp_path / "s.bin"), "--out", out).returncode == 0
    segments, fn = force_chains.contact_segments(meshio.read(out))
    assert fn == pytest.approx([KN * 1e-4, KN * (0.5 * 1e-5 + 4e-5)], rel=1e-6)
    assert segments[0].ravel().tolist() == pytest.approx([0.0, 0.0, 1.9e-3, 0.0])
    picture = tmp_path / "chains.png"
    result = subprocess.run([str(REPO / "pipeline" / "figures" / "force_chains.py"), "--vtu",
                             str(out), "--out", str(picture)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
