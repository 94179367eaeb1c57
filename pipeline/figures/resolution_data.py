"""Shared loader of the resolution figures (Figs. 12-15): reads only results/<name>/.

Each packing's results/<name>/resolution/<case>/summary.json (pipeline/resolution_tables.py)
holds every run's frequency, mid-model c_p, segment speeds, section heights, peak amplitudes,
amplitude loss and lambda/d; results/<name>/packing/<case>/report.json the mean radius.
"""
import glob
import json
import os

import matplotlib

matplotlib.use("Agg")  # no display on CI machines

# Fixed colour and order per packing, so every figure matches.
ORDER = ["bpm", "rectangular", "hexa_kn_ks", "hexa_kn_2.5ks"]
LABELS = {"bpm": "BPM", "rectangular": "Rectangular", "hexa_kn_ks": "Hexa kn=ks",
          "hexa_kn_2.5ks": "Hexa kn=2.5ks"}


def load_summaries(results_dir):
    """{case: summary} in a fixed order (paper packings first)."""
    out = {}
    for path in glob.glob(os.path.join(results_dir, "resolution", "*", "summary.json")):
        with open(path) as handle:
            out[os.path.basename(os.path.dirname(path))] = json.load(handle)
    if not out:
        raise SystemExit(f"error: {results_dir}/resolution holds no summary.json")
    rank = {c: k for k, c in enumerate(ORDER)}
    return dict(sorted(out.items(), key=lambda kv: (rank.get(kv[0], len(ORDER)), kv[0])))


def label(case):
    return LABELS.get(case, case)


def colour(case, cases):
    return f"C{list(cases).index(case)}"
