"""bench/main_job_stages.py on a synthetic Snakemake log: wall and core-seconds per rule, and the
floor they set on the cores given (two jobs side by side on 2 cores, then one on both)."""
import subprocess
import sys

from conftest import REPO

LOG = """Provided cores: 2
[Thu Dec 17 05:00:00 2026]
rule packing:
    jobid: 1
    wildcards: case=a
    threads: 1

[Thu Dec 17 05:00:00 2026]
rule packing:
    jobid: 2
    wildcards: case=b
    threads: 1

[Thu Dec 17 05:00:10 2026]
Finished job 1.
[Thu Dec 17 05:00:20 2026]
Finished job 2.
[Thu Dec 17 05:00:20 2026]
rule joint_compress:
    jobid: 3
    threads: 2

[Thu Dec 17 05:01:00 2026]
Finished job 3.
"""


def test_wall_and_core_seconds_per_rule(tmp_path):
    log = tmp_path / "x.snakemake.log"
    log.write_text(LOG)
    out = subprocess.run([sys.executable, str(REPO / "bench" / "main_job_stages.py"), str(log),
                          "--jobs"], capture_output=True, text=True, check=True).stdout
    rows = {line.split()[0]: line.split()[1:] for line in out.splitlines()
            if line.startswith(("packing ", "joint_compress "))}
    assert rows["packing"] == ["2", "1", "30", "30"]       # 10 s + 20 s, one thread each
    assert rows["joint_compress"] == ["1", "2", "40", "80"]  # 40 s on two threads
    assert "3 jobs in 60 s; 110 core-s, which 2 cores cannot run in less than 55 s" in out
    assert "    20     60    40 s  t2  joint_compress" in out
