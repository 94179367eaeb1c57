#!/usr/bin/python3
"""Figure: measured P-wave speed against Ricker frequency for each packing.

Reads only the study's results database. Points are the peak-arrival and
cross-correlation speeds of the waves stage; the dotted horizontal line of
each packing is the analytic long-wave c_p that the packing reported (the
injection stage stores it as its absorbing-boundary speed absorb_cp_m_s).
A lower panel shows each measured speed relative to its analytic value.
"""
import argparse
import json
import sqlite3
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # no display on CI machines
import matplotlib.pyplot as plt  # noqa: E402

from figure_output import save_png  # noqa: E402


def load(db_path):
    """Return {packing: {"f": [...], "c_p_peak": [...], "c_p_xcorr": [...], "analytic": c}}."""
    con = sqlite3.connect(f"file:{db_path}?mode=ro", uri=True)
    data = defaultdict(lambda: defaultdict(list))
    # A waves case is "<packing>/<frequency label>"; its frequency is in the inject run's params.
    rows = con.execute("""
        SELECT w.case_name, i.params_json, m.name, m.value
        FROM runs w JOIN runs i ON i.stage = 'inject' AND i.case_name = w.case_name
        JOIN metrics m ON m.run_id = w.run_id AND m.name IN ('c_p_peak', 'c_p_xcorr')
        WHERE w.stage = 'waves' AND w.status = 'ok'""").fetchall()
    points = defaultdict(dict)
    for case_name, inject_params, name, value in rows:
        packing = case_name.split("/")[0]
        params = json.loads(inject_params)
        points[(packing, params["frequency_Hz"])][name] = value
        data[packing]["analytic"] = params["absorb_cp_m_s"]
    for (packing, f), metrics in sorted(points.items()):
        data[packing]["f"].append(f)
        for name in ("c_p_peak", "c_p_xcorr"):
            data[packing][name].append(metrics.get(name, float("nan")))
    if not data:
        raise SystemExit(f"error: {db_path} holds no successful waves runs")
    return data


def plot(data, out_path):
    """Top: speeds with the analytic lines. Bottom: deviation from analytic, which the
    top panel's 4800-6300 m/s range makes invisible."""
    fig, (ax, dev) = plt.subplots(2, 1, figsize=(7.5, 6.4), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 2]}, constrained_layout=True)
    for i, (packing, d) in enumerate(sorted(data.items())):
        colour = f"C{i}"
        f_kHz = [f / 1000 for f in d["f"]]
        for name, style, label in (("c_p_peak", "o-", "peak"),
                                   ("c_p_xcorr", "s--", "cross-correlation")):
            ax.plot(f_kHz, d[name], style, color=colour, mfc="none" if "s" in style else colour,
                    label=f"{packing} ({label})")
            dev.plot(f_kHz, [100 * (c / d["analytic"] - 1) for c in d[name]], style,
                     color=colour, mfc="none" if "s" in style else colour)
        ax.axhline(d["analytic"], color=colour, ls=":", lw=1.2)
        ax.annotate(f"analytic {d['analytic']:.0f} m/s", (0.5, d["analytic"]),
                    xycoords=("axes fraction", "data"), ha="center", va="bottom",
                    fontsize=7, color=colour)
    # Log axis because the study's frequencies double from one run to the next;
    # ticks at the measured frequencies, in plain numbers.
    dev.set_xscale("log")
    frequencies_kHz = sorted({f / 1000 for d in data.values() for f in d["f"]})
    dev.set_xticks(frequencies_kHz, [f"{f:g}" for f in frequencies_kHz])
    dev.minorticks_off()
    dev.axhline(0.0, color="0.4", lw=0.8)
    dev.set_xlabel("Ricker central frequency (kHz)")
    dev.set_ylabel("measured / analytic − 1 (%)")
    ax.set_ylabel("P-wave speed $c_p$ (m/s)")
    ax.set_title("Measured P-wave speed of the organised packings")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    for axis in (ax, dev):
        axis.grid(True, alpha=0.3)
    save_png(fig, out_path, dpi=150)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--db", required=True, help="results/<name>/results.sqlite")
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args()
    plot(load(args.db), args.out)


if __name__ == "__main__":
    main()
