#!/usr/bin/python3
"""Time per stage of a finished Snakemake run, from its log (.snakemake/log/*.snakemake.log).

    bench/main_job_stages.py [LOG] [--jobs]

LOG defaults to the newest log in .snakemake/log/. Prints, per rule, the jobs, their threads,
the summed wall time of its jobs and their core-seconds (wall x threads), then the run's wall
time and the floor the core-seconds set on the cores given (their sum over the cores). With
--jobs, every job with its start and end, in seconds from the first job. Snakemake stamps its
log to the second, so each job is known to about 1 s; a study of 200 short jobs carries that
much uncertainty in its core-seconds.
"""
import datetime
import glob
import os
import re
import sys

STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ [\d:]+ \d{4})\]$")


def parse(path):
    """[{rule, wildcards, threads, start, end}] in seconds from the first stamp; cores given."""
    t = t0 = None
    jobs, current, cores = {}, None, None
    with open(path) as handle:
        for line in handle:
            line = line.rstrip("\n")
            if m := STAMP.match(line):
                t = datetime.datetime.strptime(m[1], "%a %b %d %H:%M:%S %Y")
                t0 = t0 or t
            elif m := re.match(r"^Provided cores: (\d+)", line):
                cores = int(m[1])
            elif m := re.match(r"^(?:local)?rule (\w+):", line):
                current = {"rule": m[1], "start": t, "threads": 1, "wildcards": ""}
            elif current and (m := re.match(r"^\s+jobid: (\d+)", line)):
                jobs[m[1]] = current
            elif current and (m := re.match(r"^\s+threads: (\d+)", line)):
                current["threads"] = int(m[1])
            elif current and (m := re.match(r"^\s+wildcards: (.*)", line)):
                current["wildcards"] = m[1]
            elif (m := re.match(r"^Finished job (\d+)\.", line)) and m[1] in jobs:
                jobs[m[1]]["end"] = t
    done = [j for j in jobs.values() if "end" in j]
    for j in done:
        j["start"], j["end"] = ((j[k] - t0).total_seconds() for k in ("start", "end"))
    return sorted(done, key=lambda j: j["start"]), cores or 1


def main(argv):
    show_jobs = "--jobs" in argv
    paths = [a for a in argv if not a.startswith("--")]
    path = paths[0] if paths else max(glob.glob(".snakemake/log/*.snakemake.log"),
                                      key=os.path.getmtime)
    jobs, cores = parse(path)
    if not jobs:
        sys.exit(f"{path}: no finished job in this log")
    if show_jobs:
        for j in jobs:
            print(f"{j['start']:6.0f} {j['end']:6.0f} {j['end'] - j['start']:5.0f} s  "
                  f"t{j['threads']}  {j['rule']} {j['wildcards']}")
        print()
    by_rule = {}
    for j in jobs:
        r = by_rule.setdefault(j["rule"], {"jobs": 0, "threads": j["threads"], "wall": 0.0,
                                           "core": 0.0})
        r["jobs"] += 1
        r["wall"] += j["end"] - j["start"]
        r["core"] += (j["end"] - j["start"]) * j["threads"]
    print(f"{'rule':32s} {'jobs':>4s} {'thr':>3s} {'wall s':>7s} {'core s':>7s}")
    for name, r in sorted(by_rule.items(), key=lambda kv: -kv[1]["core"]):
        print(f"{name:32s} {r['jobs']:4d} {r['threads']:3d} {r['wall']:7.0f} {r['core']:7.0f}")
    total = sum(r["core"] for r in by_rule.values())
    span = max(j["end"] for j in jobs)
    print(f"\n{path}: {len(jobs)} jobs in {span:.0f} s; {total:.0f} core-s, "
          f"which {cores} cores cannot run in less than {total / cores:.0f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
