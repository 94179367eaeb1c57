"""Run one stage executable for one case and record its provenance.

Every job writes the exact params.json it hands to the executable and a
run.json that the results database ingests:
{stage, case, params, param_hash, git_rev, wall_time_s, status, metrics}.
"""
import hashlib
import json
import os
import subprocess
import tempfile
import time


def canonical_json(obj):
    """One byte-exact text per parameter set, so equal parameters hash equally."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False)


def param_hash(params):
    return hashlib.sha256(canonical_json(params).encode()).hexdigest()


def write_atomic(path, fill, mode="w"):
    """fill(handle) writes the content into a temp file in the same folder, which is then
    renamed to path, so readers never see half a file; mode "wb" for binary content."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=os.path.splitext(path)[1])
    try:
        with os.fdopen(fd, mode) as handle:
            fill(handle)
        mask = os.umask(0)  # mkstemp's 0600 would hide the file from the others
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_text_atomic(path, text):
    write_atomic(path, lambda handle: handle.write(text))


def write_json_atomic(path, obj):
    write_text_atomic(path, json.dumps(obj, indent=2, sort_keys=True, allow_nan=False) + "\n")


def git_rev(repo_dir):
    """Commit of the code that produced a result; '-dirty' if the tree had local changes."""
    try:
        rev = subprocess.run(["git", "-C", repo_dir, "rev-parse", "HEAD"], check=True,
                             capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", repo_dir, "status", "--porcelain",
                                "--untracked-files=no"], check=True,
                               capture_output=True, text=True).stdout.strip()
        return rev + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def run_stage(*, stage, case, executable, params, params_path, run_path, log_path,
              args, metrics_json, repo_dir, threads=1):
    """Write params.json, run `executable --params params.json *args`, then write run.json.

    stderr goes to log_path. metrics_json is the executable's result file
    whose top-level "metrics" list is copied into run.json. A failing
    executable still leaves run.json with status "failed" (Snakemake removes
    it with the other outputs, but the log keeps the executable's message).
    OpenMP is limited to the job's Snakemake threads so that parallel jobs do
    not oversubscribe the cores.
    """
    write_json_atomic(params_path, params)
    command = [os.path.abspath(executable), "--params", params_path, *args]
    start = time.monotonic()
    with open(log_path, "w") as log:
        log.write("$ " + " ".join(command) + "\n")
        log.flush()
        env = dict(os.environ, OMP_NUM_THREADS=str(threads))
        result = subprocess.run(command, stdout=log, stderr=log, env=env)
    wall_time_s = time.monotonic() - start

    metrics = []
    status = "ok" if result.returncode == 0 else f"failed (exit {result.returncode})"
    if result.returncode == 0:
        with open(metrics_json) as handle:
            metrics = json.load(handle).get("metrics", [])
    record = {
        "stage": stage,
        "case": case,
        "params": params,
        "param_hash": param_hash(params),
        "git_rev": git_rev(repo_dir),
        "wall_time_s": wall_time_s,
        "status": status,
        "metrics": metrics,
    }
    write_json_atomic(run_path, record)
    if result.returncode != 0:
        raise RuntimeError(f"{stage} {case}: {executable} exited with {result.returncode}; "
                           f"see {log_path}")
    return record
