#!/usr/bin/python3
"""The roughness study's report (results/<name>/roughness/report.md; docs/roughness_study.md).

  report_roughness.py OUT.md SUMMARY.json...

Reads only the per-joint summaries given and the run records beside them under
results/<name>/roughness/: the roughness of every joint (ball surface beside its profile), its
Bandis fit and initial apertures, the spread of each (H, offset) pair over its seeds, K_inc,
K_T and K_R at every wave stress, the contact-spacing test and the time each stage took.
"""
import glob
import json
import math
import os
import sys

from stage_runner import write_text_atomic


def fmt(v, scale=1.0, digits=3):
    return "–" if v is None else f"{v * scale:.{digits}g}"


def scaled(v, scale):
    """v in the table's unit; None (no fit) stays None rather than printing as 0."""
    return None if v is None else v * scale


def spread(values):
    """'mean (min–max)' of the values present."""
    vs = [v for v in values if v is not None]
    if not vs:
        return "–"
    return f"{sum(vs) / len(vs):.3g} ({min(vs):.3g}–{max(vs):.3g})"


def label(j):
    return j["joint"]


def joint_table(summaries):
    out = ["| joint | H | offset (mm) | Z2 profile | Z2 balls | JRC profile | JRC balls | "
           "rms profile (mm) | rms balls (mm) | aperture mean ± sd (mm) | K_ni (GPa/m) | "
           "V_m (mm) | Bandis rms residual |", "|" + "---|" * 13]
    for s in summaries:
        r, a, b, j = s["roughness"], s["aperture"], s["bandis"], s["joint"]
        out.append(f"| {label(j)} | {fmt(j['hurst'])} | {fmt(j['upper_offset_m'], 1e3)} | "
                   f"{fmt(r['z2_input'])} | {fmt(r['z2_balls'])} | {fmt(r['jrc_input'])} | "
                   f"{fmt(r['jrc_balls'])} | {fmt(r['rms_height_m_input'], 1e3)} | "
                   f"{fmt(r['rms_height_m_balls'], 1e3)} | {fmt(a['mean_m'], 1e3)} ± "
                   f"{fmt(a['std_m'], 1e3)} | {fmt(b.get('K_ni_Pa_per_m'), 1e-9)} | "
                   f"{fmt(b.get('V_m_m'), 1e3)} | {fmt(b.get('rms_relative'))} |")
    return out


def z2_by_spacing(summaries):
    spacings = [row["diameters"] for row in summaries[0]["roughness"]["by_spacing"]]
    head = " | ".join(f"{d} d: profile / balls" for d in spacings)
    out = [f"| joint | {head} |", "|---|" + "---|" * len(spacings)]
    for s in summaries:
        cells = []
        for row in s["roughness"]["by_spacing"]:
            p = 0.5 * (row["lower_input_z2"] + row["upper_input_z2"])
            q = 0.5 * (row["lower_balls_z2"] + row["upper_balls_z2"])
            cells.append(f"{p:.3g} / {q:.3g}")
        out.append(f"| {label(s['joint'])} | " + " | ".join(cells) + " |")
    return out


def group_table(summaries):
    groups = {}
    for s in summaries:
        j = s["joint"]
        key = ("flat", 0.0) if j["kind"] == "flat" else (j["hurst"], j["upper_offset_m"])
        groups.setdefault(key, []).append(s)
    out = ["| H | offset (mm) | joints | JRC profile | K_ni (GPa/m) | V_m (mm) | "
           "aperture mean (mm) |", "|---|---|---|---|---|---|---|"]
    for (h, o), ss in sorted(groups.items(), key=lambda kv: str(kv[0])):
        out.append(f"| {h if h == 'flat' else fmt(h)} | {fmt(o, 1e3)} | {len(ss)} | "
                   f"{spread([s['roughness']['jrc_input'] for s in ss])} | "
                   f"{spread([scaled(s['bandis'].get('K_ni_Pa_per_m'), 1e-9) for s in ss])} | "
                   f"{spread([scaled(s['bandis'].get('V_m_m'), 1e3) for s in ss])} | "
                   f"{spread([s['aperture']['mean_m'] * 1e3 for s in ss])} |")
    return out


def stress_table(summaries):
    out = ["| joint | stress (MPa) | contacts | spacing (mm) | λ / spacing | K_inc (GPa/m) | "
           "K_T (GPa/m) | K_R (GPa/m) | K_T / K_inc | K_R / K_inc | √(R²+T²) | warnings |",
           "|" + "---|" * 12]
    for s in summaries:
        for r in s["stresses"]:
            out.append(f"| {label(s['joint'])} | {r['stress_Pa'] / 1e6:g} | {r['joint_contacts']} | "
                       f"{fmt(r['contact_spacing_m'], 1e3)} | {fmt(r['wavelength_over_spacing'])} | "
                       f"{fmt(r['K_inc_Pa_per_m'], 1e-9)} | {fmt(r['K_T_Pa_per_m'], 1e-9)} | "
                       f"{fmt(r['K_R_Pa_per_m'], 1e-9)} | {fmt(r['K_T_over_K_inc'])} | "
                       f"{fmt(r['K_R_over_K_inc'])} | {fmt(r['energy_norm_band'], 1, 4)} | "
                       f"{len(r['extraction_warnings'])} |")
    return out


def ranks(values):
    """Ranks from 0, ties sharing their mean rank (many joints share a contact count), so that
    the correlation does not depend on the order of the joints."""
    order = sorted(range(len(values)), key=lambda k: values[k])
    r = [0.0] * len(values)
    start = 0
    while start < len(order):
        end = start
        while end + 1 < len(order) and values[order[end + 1]] == values[order[start]]:
            end += 1
        for k in order[start:end + 1]:
            r[k] = 0.5 * (start + end)
        start = end + 1
    return r


def spearman(xs, ys):
    """Spearman's rank correlation: Pearson's of the ranks; None for fewer than three points."""
    if len(xs) < 3:
        return None
    rx, ry = ranks(xs), ranks(ys)
    mx, my = sum(rx) / len(rx), sum(ry) / len(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx, syy = sum((a - mx) ** 2 for a in rx), sum((b - my) ** 2 for b in ry)
    return sxy / math.sqrt(sxx * syy) if sxx and syy else None


def runs_of(s):
    return s["stresses"] + s.get("series", [])


def across_frequency(summaries):
    """At one joint and stress the contacts are fixed and only the wavelength changes: the
    rank correlation of K_T / K_inc with lambda / s over the frequencies, per joint-stress."""
    rhos = []
    for s in summaries:
        for stress in sorted({r["stress_Pa"] for r in s.get("series", [])}):
            rows = [r for r in runs_of(s) if r["stress_Pa"] == stress
                    and r["wavelength_over_spacing"] and r["K_T_over_K_inc"]]
            rho = spearman([r["wavelength_over_spacing"] for r in rows],
                           [r["K_T_over_K_inc"] for r in rows])
            if rho is not None:
                rhos.append(rho)
    if not rhos:
        return []
    return ["", f"Across frequency at a fixed joint and stress ({len(rhos)} joint-stresses, "
            f"the contacts fixed): Spearman of K_T / K_inc with λ / spacing is positive in "
            f"{sum(r > 0 for r in rhos)}, negative in {sum(r < 0 for r in rhos)}; mean "
            f"{sum(rhos) / len(rhos):.3g}."]


def series_table(summaries):
    rows = [(s, r) for s in summaries for r in s.get("series", [])]
    if not rows:
        return []
    out = ["## Frequency series", "",
           "| joint | stress (MPa) | f (kHz) | λ / spacing | K_T / K_inc | K_R / K_inc | √(R²+T²) "
           "| warnings |", "|" + "---|" * 8]
    for s, r in rows:
        out.append(f"| {label(s['joint'])} | {r['stress_Pa'] / 1e6:g} | {r['frequency_Hz'] / 1e3:g} | "
                   f"{fmt(r['wavelength_over_spacing'])} | {fmt(r['K_T_over_K_inc'])} | "
                   f"{fmt(r['K_R_over_K_inc'])} | {fmt(r['energy_norm_band'], 1, 4)} | "
                   f"{len(r['extraction_warnings'])} |")
    return out + [""]


def spacing_test(summaries):
    pts = [(r["wavelength_over_spacing"], r["K_T_over_K_inc"], r["stress_Pa"])
           for s in summaries for r in runs_of(s)
           if r["wavelength_over_spacing"] and r["K_T_over_K_inc"]]
    if not pts:
        return ["No joint and stress has both λ / spacing and K_T / K_inc: the test cannot be made."]
    rho = spearman([p[0] for p in pts], [p[1] for p in pts])
    lo = [p[1] for p in pts if p[0] < 20]
    hi = [p[1] for p in pts if p[0] >= 20]
    med = lambda ys: sorted(ys)[len(ys) // 2] if ys else None
    out = [f"{len(pts)} points (joints × stresses × frequencies). Spearman's rank correlation of K_T / K_inc "
           f"with λ / spacing: {fmt(rho)}. Median K_T / K_inc where λ / spacing < 20: "
           f"{fmt(med(lo))} ({len(lo)} points); where ≥ 20: {fmt(med(hi))} ({len(hi)} points).",
           "",
           "The contact count rises with stress, so the pooled correlation mixes the spacing "
           "with the stress. At one stress (every frequency run there) the joints differ in "
           "their contacts and the wavelengths:",
           "", "| stress (MPa) | runs | λ / spacing | K_T / K_inc | Spearman |",
           "|---|---|---|---|---|"]
    for stress in sorted({p[2] for p in pts}):
        at = [p for p in pts if p[2] == stress]
        xs, ys = [p[0] for p in at], [p[1] for p in at]
        out.append(f"| {stress / 1e6:g} | {len(at)} | {min(xs):.3g}–{max(xs):.3g} | "
                   f"{min(ys):.3g}–{max(ys):.3g} | {fmt(spearman(xs, ys))} |")
    out += across_frequency(summaries)
    out += ["", "The hypothesis predicts a positive correlation, with the ratio nearer 1 at "
            "large λ / spacing; the signs and sizes above are what this study measured, not a "
            "verdict fitted to them."]
    return out


def stage_times(root):
    times = {}
    for path in glob.glob(os.path.join(root, "*", "**", "run.json"), recursive=True):
        with open(path) as h:
            run = json.load(h)
        times.setdefault(run["stage"], []).append(run.get("wall_time_s") or 0.0)
    out = ["| stage | runs | wall time (s) |", "|---|---|---|"]
    for stage, ts in sorted(times.items()):
        out.append(f"| {stage} | {len(ts)} | {sum(ts):.0f} |")
    out.append(f"| all | {sum(len(t) for t in times.values())} | "
               f"{sum(sum(t) for t in times.values()):.0f} |")
    return out


def report(summaries, root):
    f = summaries[0]["stresses"][0]["frequency_Hz"] if summaries[0]["stresses"] else None
    lines = ["# Roughness study", "",
             f"{len(summaries)} joints, one of them the paper's flat cut, in the joint specimen "
             f"({summaries[0]['width_m'] * 1e3:g} mm wide); P waves at {fmt(f, 1e-3)} kHz. "
             "Method and choices: docs/roughness_study.md. Z2 and JRC at one ball diameter, the "
             "mean of both halves.", "",
             "![K_ni and V_m against JRC](figures/roughness_bandis_vs_jrc.png)", "",
             "![K_T / K_inc against wavelength over contact spacing]"
             "(figures/roughness_stiffness_vs_spacing.png)", "",
             "![Active contacts against stress](figures/roughness_contacts_vs_stress.png)", "",
             "![Closure curves and Bandis fits](figures/roughness_closure.png)", "",
             "## Contact-spacing test", "", *spacing_test(summaries), "",
             "## Spread over seeds (mean, least–greatest)", "", *group_table(summaries), "",
             "## Joints", "", *joint_table(summaries), "",
             "## Z2 of the profile and of the ball surface, by sampling interval (d: ball "
             "diameters)", "", *z2_by_spacing(summaries), "",
             "## At the wave stresses", "", *stress_table(summaries), "",
             *series_table(summaries),
             "## Time per stage (sum of the runs' wall times)", "", *stage_times(root), ""]
    return "\n".join(lines)


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out, paths = argv[0], argv[1:]
    summaries = []
    for path in paths:
        with open(path) as h:
            summaries.append(json.load(h))
    root = os.path.dirname(os.path.abspath(out))
    write_text_atomic(out, report(summaries, root))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
