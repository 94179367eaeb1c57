"""pipeline/reproduce.sh after a kill: the stale lock is removed, the rerun completes, and its
artefacts equal those of a run that was never interrupted.

Cheap on purpose: a copy of the pipeline with the stand-in executables (stub_executable.py),
one packing at two frequencies, up to the results database (no figures). dynamic-inject sleeps
before it runs, so that the kill lands while injections are running."""
import json
import os
import shutil
import signal
import sqlite3
import subprocess
import time

import pytest
import yaml

from conftest import REPO

STUB = REPO / "tests" / "python" / "stub_executable.py"
TARGET = "results/recovery/results.sqlite"


def pipeline_copy(root):
    """The Snakefile, configs and pipeline/ in root, the stand-ins in root/stub_bin."""
    root.mkdir(parents=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copy(REPO / "Snakefile", root / "Snakefile")
    for folder in ("configs", "pipeline"):
        shutil.copytree(REPO / folder, root / folder, ignore=ignore)
    real = root / "stub_bin" / "real"
    real.mkdir(parents=True)
    for name in ("packing", "dynamic-inject", "extract-waves"):
        shutil.copy(STUB, real / name)
        os.chmod(real / name, 0o755)
        delay = "1" if name == "dynamic-inject" else "0"
        (root / "stub_bin" / name).write_text(
            f'#!/bin/sh\nsleep {delay}\nexec "$(dirname "$0")/real/{name}" "$@"\n')
        os.chmod(root / "stub_bin" / name, 0o755)
    config = yaml.safe_load((REPO / "configs" / "quick.yaml").read_text())
    config.update(name="recovery", bin_dir=str(root / "stub_bin"), joint={"enabled": False},
                  verification={"enabled": False})
    # one lattice: the stand-ins have no compress, which the BPM's uniaxial test needs
    config["packings"] = {"hexa_kn_ks": {"enabled": False}, "hexa_kn_2.5ks": {"enabled": False},
                          "bpm": {"enabled": False}}
    config["waves"]["frequencies_Hz"] = [20000, 40000, 80000, 160000]
    (root / "configs" / "recovery.yaml").write_text(yaml.safe_dump(config))
    return root


def reproduce(root, **kwargs):
    env = dict(os.environ, BPMWAVE_SKIP_BOOTSTRAP="1")
    return subprocess.Popen([str(root / "pipeline" / "reproduce.sh"), "recovery", TARGET],
                            cwd=root, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, **kwargs)


def finish(process, timeout=300):
    out, err = process.communicate(timeout=timeout)
    assert process.returncode == 0, f"reproduce.sh failed:\n{out}\n{err}"
    return err


def kill_mid_way(root):
    """Start the run in its own process group; SIGKILL the whole group (Snakemake and its
    running jobs, as a batch system or the OOM killer would) once the first injection is done
    and others are running."""
    process = reproduce(root, start_new_session=True)
    results = root / "results" / "recovery"
    deadline = time.monotonic() + 240
    while not list(results.glob("inject/*/*/run.json")):
        assert process.poll() is None, "the run ended before it could be killed"
        assert time.monotonic() < deadline, "no injection finished in time"
        time.sleep(0.05)
    # and then while a job runs: Snakemake marks a job's outputs incomplete from its start to
    # its end, and between two jobs nothing is marked (each injection sleeps 1 s first)
    incomplete = root / ".snakemake" / "incomplete"
    while not (incomplete.is_dir() and list(incomplete.iterdir())):
        assert process.poll() is None, "the run ended before it could be killed"
        assert time.monotonic() < deadline, "no job was running to be killed"
        time.sleep(0.01)
    os.killpg(process.pid, signal.SIGKILL)
    process.communicate()
    assert not (results / "results.sqlite").exists(), "killed too late: nothing to recover"
    # jobs were running when the kill came: Snakemake marked their outputs incomplete
    assert list((root / ".snakemake" / "incomplete").iterdir()), "no job was interrupted"


# time fields: they measure the run, not its result
TIMES = {"wall_time_s"}


def comparable(path):
    if path.name == "results.sqlite":
        con = sqlite3.connect(path)
        runs = con.execute("SELECT stage, case_name, params_json, param_hash, git_rev, status "
                           "FROM runs ORDER BY stage, case_name").fetchall()
        metrics = con.execute("SELECT r.stage, r.case_name, m.name, m.value, m.unit FROM metrics m"
                              " JOIN runs r USING (run_id) WHERE m.name NOT IN ('wall_time') "
                              "ORDER BY 1, 2, 3").fetchall()
        con.close()
        return runs, metrics
    if path.name == "run.json":
        record = json.loads(path.read_text())
        return {k: v for k, v in record.items() if k not in TIMES}
    return path.read_bytes()


def artefacts(root):
    """{relative path: content}, logs left out (they name the folder they ran in)."""
    results = root / "results" / "recovery"
    return {str(p.relative_to(results)): comparable(p) for p in sorted(results.rglob("*"))
            if p.is_file() and p.name != "log" and not p.name.endswith(".log")}


@pytest.mark.slow
def test_rerun_after_a_kill_completes_with_identical_artefacts(tmp_path):
    killed = pipeline_copy(tmp_path / "killed")
    clean = pipeline_copy(tmp_path / "clean")
    kill_mid_way(killed)
    assert [p for p in (killed / ".snakemake" / "locks").iterdir()], "the kill left no lock"
    err = finish(reproduce(killed))
    assert "removing the stale lock" in err
    finish(reproduce(clean))
    a, b = artefacts(killed), artefacts(clean)
    assert a.keys() == b.keys()
    assert [k for k in a if a[k] != b[k]] == []
    assert not list((killed / "results").rglob(".tmp*")), "a temporary file survived the kill"


def test_a_live_snakemake_keeps_its_lock(tmp_path):
    root = pipeline_copy(tmp_path / "live")
    locks = root / ".snakemake" / "locks"
    locks.mkdir(parents=True)
    (locks / "0.input.lock").write_text("")
    # a process that looks like Snakemake (argv[0] "snakemake") running in the folder
    holder = subprocess.Popen(["bash", "-c", "exec -a snakemake sleep 60"], cwd=root)
    try:
        time.sleep(0.2)
        process = reproduce(root)
        _, err = process.communicate(timeout=60)
    finally:
        holder.kill()
        holder.wait()
    assert process.returncode == 3, err
    assert f"running snakemake (pid {holder.pid})" in err
    assert (locks / "0.input.lock").exists()
