#!/usr/bin/python3
"""Figure 10b: the jointed specimen, its gauge and the wave runs' probe sections.

Static contract (--compress <joint-dir>/compress/result.json); the other inputs are found
beside it, all in <joint-dir>: the joint packing's report (packing/report.json: the specimen's
bounding box), and one wave run's inject/<label>/params.json and summary.json (the lowest wave
stress unless --wave-label names one). Heights are above the specimen's bottom. The sections
are where dynamic-inject puts them: input at input_height_m, reflected reflected_offset_m below
the joint, transmitted top_offset_m below the top (kernels/src/scenarios/joint_dynamic.cpp), at the
nominal heights. The dots are the points at mid-width of equal slices of the width; the probes
are the balls nearest them (kernels/include/bpm/scenarios/wave.hpp).
"""
import os

from joint_compress_data import load_json, refuse, run, save, static_args  # Agg backend first

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

MM = 1e3  # m -> mm
ZOOM_M = 0.025  # half-height of the close-up around the joint
COLOURS = {"input": "tab:green", "reflected": "tab:orange", "transmitted": "tab:purple"}


def lowest_wave_label(joint_dir):
    """The label of the lowest-stress wave run that has its params.json."""
    folder = os.path.join(joint_dir, "inject")
    found = []
    for label in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        path = os.path.join(folder, label, "params.json")
        if os.path.isfile(path):
            found.append((load_json(path)["stress_Pa"], label))
    if not found:
        refuse(f"no wave run in {folder} (no <label>/params.json)")
    return min(found)[1]


def specimen_box(report):
    """(x0, width, y0, height) in m: the bounding box, or the nominal size at the origin."""
    if "bounding_box_m" in report:
        x0, x1, y0, y1 = report["bounding_box_m"]
        return x0, x1 - x0, y0, y1 - y0
    return 0.0, report["width_m"], 0.0, report["height_m"]


def section_heights(params, summary, height_m):
    """{section: height above the bottom (m)} of one wave run, as dynamic-inject places them."""
    return {"input": params["input_height_m"],
            "reflected": summary["joint_height_m"] - params["reflected_offset_m"],
            "transmitted": height_m - params["top_offset_m"]}


def draw_specimen(ax, box, joint_m, sections, gauge, n_probes):
    width, height = box[1] * MM, box[3] * MM
    probe_x = [(k + 0.5) / n_probes * width for k in range(n_probes)]
    ax.add_patch(Rectangle((0, 0), width, height, fill=False, lw=1.2))
    band = (gauge["half_length_m"] + gauge["band_half_width_m"]) * MM
    ax.add_patch(Rectangle((0, joint_m * MM - band), width, 2 * band, color="tab:blue",
                           alpha=0.3, lw=0))
    ax.plot([0, width], [joint_m * MM] * 2, color="k", lw=1.5)
    ax.text(width * 1.05, joint_m * MM,
            f"joint {joint_m * MM:.1f} mm\n(gauge bands to +-{band:.0f} mm)", va="center",
            fontsize=7)
    for name, h in sections.items():
        ax.plot([0, width], [h * MM] * 2, "--", color=COLOURS[name], lw=1.2)
        ax.plot(probe_x, [h * MM] * n_probes, ".", color=COLOURS[name])
        ax.text(width * 1.05, h * MM, f"{name} {h * MM:.1f} mm", va="center", fontsize=7,
                color=COLOURS[name])
    ax.set_xlim(-0.1 * width, 3.4 * width)
    ax.set_ylim(-0.03 * height, 1.03 * height)
    ax.set_aspect("equal")
    ax.set_xticks([0, round(width)])
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("height above the bottom (mm)")
    ax.set_title("(a) specimen and probe sections", fontsize=9)


def draw_gauge(ax, box, joint_m, gauge, profile):
    width = box[1]
    h, b = gauge["half_length_m"], gauge["band_half_width_m"]
    for centre in (joint_m - h, joint_m + h):
        ax.axhspan((centre - b) * MM, (centre + b) * MM, color="tab:blue", alpha=0.35, lw=0)
    ax.axhline(joint_m * MM, color="k", lw=1.0, label="joint line (joint_y_m)")
    if profile:  # the faces after the cut, shifted as the box is
        x = [(v - box[0]) * MM for v in profile["x_m"]]
        for key in ("lower_m", "upper_m"):
            ax.plot(x, [(v - box[2]) * MM for v in profile[key]], color="0.5", lw=0.7)
    ax.plot([], [], "s", color="tab:blue", alpha=0.5,
            label=f"gauge bands: +-{h * MM:g} mm, {2 * b * MM:g} mm thick")
    ax.set_xlim(0, width * MM)
    ax.set_ylim((joint_m - ZOOM_M) * MM, (joint_m + ZOOM_M) * MM)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_title("(b) the joint and the gauge", fontsize=9)
    ax.legend(fontsize=7, loc="upper center", ncol=2)


def main():
    a = static_args(__doc__, [("--wave-label", "wave run whose sections to draw "
                                               "(default: the lowest stress)")])
    result = load_json(a.compress)
    joint_dir = os.path.dirname(os.path.dirname(os.path.abspath(a.compress)))
    label = a.wave_label or lowest_wave_label(joint_dir)
    box = specimen_box(load_json(os.path.join(joint_dir, "packing", "report.json")))
    params = load_json(os.path.join(joint_dir, "inject", label, "params.json"))
    summary = load_json(os.path.join(joint_dir, "inject", label, "summary.json"))
    joint_m = result["joint"]["joint_y_m"] - box[2]
    sections = section_heights(params, summary, box[3])
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 7.5),
                                      gridspec_kw={"width_ratios": [1, 1.4]})
    draw_specimen(left, box, joint_m, sections, result["gauge"],
                  int(params["probes_per_section"]))
    draw_gauge(right, box, joint_m, result["gauge"], result["joint"].get("profile"))
    fig.suptitle(f"jointed specimen {box[1] * MM:.1f} x {box[3] * MM:.1f} mm; probe sections of "
                 f"the {params['stress_Pa'] / 1e6:g} MPa run, {params['probes_per_section']} "
                 "probes each", fontsize=9)
    fig.tight_layout()
    save(fig, a.out)


if __name__ == "__main__":
    run(main)
