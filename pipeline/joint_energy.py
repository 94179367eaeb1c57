#!/usr/bin/python3
"""Where the wave's energy goes at the joint: a budget from the probe records.

  joint_energy.py --joint-dir results/paper/joint --stresses 1 5 17.5 --out energy.json

The DDT's R and T come from the section average of the vertical velocity: a plane P wave.
Energy the joint sends into anything else is missing from |R|^2 + |T|^2. This budget splits
the energy in the transmitted and the reflected window (1.8 periods around the expected peak,
as the extraction's windows) three ways, each over the intact run's incident energy at the
same section, as the corrected DDT does (docs/ddt.md):
  - plane:      energy of the section-averaged v_y (what the DDT sees);
  - non-planar: the mean over the probes of v_y^2, less the plane part (v_y varying across
                the section: waves scattered by the joint's few contact points);
  - horizontal: the mean over the probes of v_x^2 (shear motion: converted and scattered S).
Energy ratios of velocity records are energy-flux ratios only up to the impedance, which is
the same rock on both sides; S waves travel slower and carry flux rho c_s v^2, so the
horizontal share is an upper bound of the S flux by c_s / c_p (about 0.6).
"""
import argparse
import json
import os
import sys

import numpy as np

# the record reader, shared with the other analyses of probe records
from bpm_traces import load_traces, probes  # noqa: F401
from stage_runner import write_text_atomic


def window(t, centre, period, what):
    """The samples within 0.9 periods of centre; a window the record does not hold in full
    would give a share of part of the wave, or 0 / 0: refused, naming it."""
    start, end = centre - 0.9 * period, centre + 0.9 * period
    if start < t[0] or end > t[-1]:
        raise ValueError(f"the {what} window, {start:.6g} to {end:.6g} s, is not inside the record "
                         f"({t[0]:.6g} to {t[-1]:.6g} s): lengthen the run's duration_s")
    return (t > start) & (t < end)


def budget(joint_path, intact_path, c_p, frequency):
    mj, dj = load_traces(joint_path)
    mi, di = load_traces(intact_path)
    t = mj["t0_s"] + np.arange(dj.shape[1]) * mj["dt_s"]
    h = [s["probe_height_m"] for s in mj["meta"]["sections"]]
    h_joint, period = mj["meta"]["joint_height_m"], 1.0 / frequency
    t_in = t[np.argmax(np.abs(probes(mj, dj, 0, "vy").mean(0)))]
    parts = {}
    # transmitted: the joint's record over the intact one at the same section and time
    w = window(t, t_in + (h[2] - h[0]) / c_p, period, "transmitted")
    incident = (probes(mi, di, 2, "vy")[:, w] ** 2).mean(0).sum()
    parts["transmitted"] = split(probes(mj, dj, 2, "vy")[:, w], probes(mj, dj, 2, "vx")[:, w],
                                 incident)
    # reflected: joint minus intact below the joint, over the intact incident there
    w_r = window(t, t_in + (2 * h_joint - h[0] - h[1]) / c_p, period, "reflected")
    w_i = window(t, t_in + (h[1] - h[0]) / c_p, period, "incident")
    incident = (probes(mi, di, 1, "vy")[:, w_i] ** 2).mean(0).sum()
    vy = probes(mj, dj, 1, "vy") - probes(mi, di, 1, "vy")
    vx = probes(mj, dj, 1, "vx") - probes(mi, di, 1, "vx")
    parts["reflected"] = split(vy[:, w_r], vx[:, w_r], incident)
    total = {k: parts["transmitted"][k] + parts["reflected"][k]
             for k in ("plane", "non_planar", "horizontal")}
    total["sum"] = sum(total.values())
    return {**parts, "total": total}


def split(vy, vx, incident):
    plane = (vy.mean(0) ** 2).sum() / incident
    per_probe = (vy ** 2).mean(0).sum() / incident
    return {"plane": plane, "non_planar": per_probe - plane,
            "horizontal": (vx ** 2).mean(0).sum() / incident}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--joint-dir", required=True)
    ap.add_argument("--stresses", nargs="+", required=True, help="stress labels, e.g. 1 17.5")
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    rows = []
    for label in a.stresses:
        run = os.path.join(a.joint_dir, "inject", label)
        with open(os.path.join(run, "params.json")) as handle:
            p = json.load(handle)
        try:
            b = budget(os.path.join(run, "traces.bin"), os.path.join(run, "reference.bin"),
                       p["absorb_cp_m_s"], p["frequency_Hz"])
        except ValueError as e:
            raise ValueError(f"{run}: {e}") from e
        rows.append({"stress_Pa": p["stress_Pa"], "label": label, **b})
    # allow_nan=False: a share that is not a number stops the job instead of writing "NaN"
    write_text_atomic(a.out, json.dumps({"rows": rows, "definition": __doc__}, indent=1,
                                        allow_nan=False))


if __name__ == "__main__":
    try:
        main()
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"joint_energy.py: error: {e}")
