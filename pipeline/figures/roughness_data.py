"""Shared by the roughness study's figures (pipeline/rules/roughness.smk): the per-joint
summaries (results/<name>/roughness/joints/<joint>/summary.json) given on the command line,
grouped by Hurst exponent and offset, the seeds of a group giving its spread."""
import argparse

from joint_compress_data import load_json, refuse  # noqa: F401 (Agg first; refuse for callers)

OFFSET_MARKERS = ["o", "^", "s", "D", "v"]


def summaries_args(description):
    p = argparse.ArgumentParser(description=description.splitlines()[0])
    p.add_argument("out", help="PNG to write")
    p.add_argument("summaries", nargs="+", help="roughness_joint summaries (JSON)")
    a = p.parse_args()
    return [load_json(path) for path in a.summaries], a


def groups(summaries):
    """{(hurst, offset_m): [summary, ...]} of the rough joints, and the flat joint (or None)."""
    out, flat = {}, None
    for s in summaries:
        j = s["joint"]
        if j["kind"] == "flat":
            flat = s
            continue
        out.setdefault((j["hurst"], j["upper_offset_m"]), []).append(s)
    return dict(sorted(out.items())), flat


def offsets(grouped):
    return sorted({o for _, o in grouped})


def hursts(grouped):
    return sorted({h for h, _ in grouped})
