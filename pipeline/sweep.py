#!/usr/bin/python3
"""Parameter sweep: one study per point, each with its own results and cache.

  pipeline/sweep.py my_sweep.yaml [snakemake arguments, e.g. --cores 2 or -n]

my_sweep.yaml is a user config (keys merged over configs/paper.yaml, as with
`snakemake --configfile`) plus a `sweep` mapping from dotted config keys to lists of values:

  name: dki
  sweep:
    joint.cut.d_ki: [0.005, 0.01, 0.02]
    joint.frequency_Hz: [15000, 30000]

Every combination (the Cartesian product, 6 here) becomes one study named
<name>-<key><value>-... (for example dki-d_ki0p005-frequency_Hz15000) with its results under
results/<that name>/; the point configs are written to results/sweeps/<name>/. Snakemake runs
once per point, so a point that is already done re-runs nothing, and a point shares nothing
with another. A key that is not in the config schema's defaults is refused before anything runs.
"""
import itertools
import os
import re
import subprocess
import sys

import yaml

from stage_runner import write_text_atomic

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STUDY_NAME = re.compile(r"[A-Za-z0-9_-]+")  # config.schema.yaml's pattern of `name`


def fail(message):
    print(f"sweep: {message}", file=sys.stderr)
    sys.exit(2)


def lookup(config, dotted):
    node = config
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return False
        node = node[part]
    return True


def override(dotted, value):
    """{'a': {'b': value}} for 'a.b'."""
    out = value
    for part in reversed(dotted.split(".")):
        out = {part: out}
    return out


def merge(base, extra):
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            merge(base[key], value)
        else:
            base[key] = value
    return base


def tag(value):
    """A value as study-name text: [A-Za-z0-9_-] only (0.005 -> 0p005, -1e-05 -> m1em05)."""
    text = str(value).replace(".", "p").replace("-", "m").replace("+", "")
    return re.sub(r"[^A-Za-z0-9_]", "_", text)


def points(user, defaults):
    sweep = user.get("sweep")
    if not isinstance(sweep, dict) or not sweep:
        fail("the config has no 'sweep' mapping of dotted keys to lists of values")
    for key, values in sweep.items():
        if not lookup(defaults, key):
            fail(f"sweep key '{key}' is not a key of configs/paper.yaml")
        if not isinstance(values, list) or not values:
            fail(f"sweep key '{key}' needs a non-empty list of values, got {values!r}")
    keys = list(sweep)
    base = {k: v for k, v in user.items() if k != "sweep"}
    name = base.get("name", defaults["name"])
    # the name becomes results/sweeps/<name>/ before Snakemake validates anything: a '/' or
    # '..' in it would write outside results/
    if not isinstance(name, str) or not STUDY_NAME.fullmatch(name):
        fail(f"name {name!r} is not a study name (allowed: [A-Za-z0-9_-]+, the schema's pattern)")
    out = []
    for combo in itertools.product(*(sweep[k] for k in keys)):
        label = "-".join(f"{k.rsplit('.', 1)[-1]}{tag(v)}" for k, v in zip(keys, combo))
        point = merge(yaml.safe_load(yaml.safe_dump(base)), {"name": f"{name}-{label}"})
        for k, v in zip(keys, combo):
            merge(point, override(k, v))
        out.append((f"{name}-{label}", point))
    return name, out


def workdir(args):
    """Snakemake's working directory: -d / --directory if given, else the repository."""
    for flag in ("-d", "--directory"):
        if flag in args and args.index(flag) + 1 < len(args):
            return os.path.abspath(args[args.index(flag) + 1])
    return REPO


def main(argv):
    if not argv or argv[0].startswith("-"):
        print(__doc__)
        return 2
    with open(argv[0]) as handle:
        user = yaml.safe_load(handle) or {}
    with open(os.path.join(REPO, "configs", "paper.yaml")) as handle:
        defaults = yaml.safe_load(handle)
    sweep_name, planned = points(user, defaults)
    folder = os.path.join(workdir(argv[1:]), "results", "sweeps", sweep_name)
    os.makedirs(folder, exist_ok=True)
    for name, point in planned:
        path = os.path.join(folder, f"{name}.yaml")
        write_text_atomic(path, yaml.safe_dump(point, sort_keys=True))  # never half a config
        print(f"sweep: study {name} ({path})", file=sys.stderr, flush=True)
        cmd = ["snakemake", "-s", os.path.join(REPO, "Snakefile"), *argv[1:], "--configfile",
               os.path.join(REPO, "configs", "paper.yaml"), path]
        code = subprocess.run(cmd, cwd=REPO).returncode
        if code != 0:
            print(f"sweep: study {name} failed (exit {code})", file=sys.stderr)
            return code
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
