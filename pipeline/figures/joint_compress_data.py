"""Shared command line of the static joint figures (Figs. 6, 9, 10a): each reads compress mode
joint's result.json (results/<name>/joint/compress/result.json) and writes one figure.
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")  # no display on CI machines


def parse(description):
    """(the result.json, the output path) from --compress and --out."""
    ap = argparse.ArgumentParser(description=description.splitlines()[0])
    ap.add_argument("--compress", required=True, help="compress mode joint result.json")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.compress) as handle:
        return json.load(handle), a.out
