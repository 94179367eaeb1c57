"""Parameter sweeps (pipeline/sweep.py): one study per point, planned with a dry run."""
import subprocess
import sys

import yaml

from conftest import REPO

TOOL = REPO / "pipeline" / "sweep.py"


def sweep(tmp_path, user, *snakemake_args):
    config = tmp_path / "sweep.yaml"
    config.write_text(yaml.safe_dump(user))
    return subprocess.run([sys.executable, str(TOOL), str(config), "-d", str(tmp_path),
                           *snakemake_args], capture_output=True, text=True, timeout=600)


def small(stub_bin, values):
    return {"name": "sw", "bin_dir": str(stub_bin), "joint": {"enabled": False},
            "verification": {"enabled": False},
            "packings": {"bpm": {"enabled": False}},
            "specimen": {"width_m": 0.03, "height_m": 0.2},
            "waves": {"frequencies_Hz": [20000], "sections_m": [0.004, 0.06, 0.10, 0.14, 0.15]},
            "sweep": {"waves.amplitude_m_s": values}}


def test_every_point_is_its_own_study(tmp_path, stub_bin):
    result = sweep(tmp_path, small(stub_bin, [0.005, 0.01]), "-n", "--cores", "1")
    assert result.returncode == 0, result.stderr
    for value, tag in ((0.005, "0p005"), (0.01, "0p01")):
        name = f"sw-amplitude_m_s{tag}"
        point = yaml.safe_load((tmp_path / "results" / "sweeps" / "sw" / f"{name}.yaml").read_text())
        assert point["waves"]["amplitude_m_s"] == value
        assert point["name"] == name and "sweep" not in point
        # each point plans its own results folder
        assert f"results/{name}/inject/" in result.stdout


def test_an_unknown_key_is_refused_before_anything_runs(tmp_path, stub_bin):
    user = small(stub_bin, [0.005])
    user["sweep"] = {"waves.amplitude": [1.0]}
    result = sweep(tmp_path, user, "-n")
    assert result.returncode == 2
    assert "waves.amplitude" in result.stderr and not (tmp_path / "results").exists()
