"""The report's joint rows (Sect. 3-4): dynamic stiffness in both bases, the static measures
beside it, the energy balance, the frequency series and the paper's claims, each judged."""
import json
import os

from joint_summary import SAME_ORDER, STATIC_DEFINITIONS
from report_rows import at_most, near, row, text_row


def _gpa(k):
    return None if k is None else k / 1e9


def stress_rows(r):
    tag = f"{r['stress_Pa'] / 1e6:g} MPa"
    paper = r["paper_K_Pa_per_m"]
    lo, hi = paper / SAME_ORDER, paper * SAME_ORDER
    out = []
    for key, name in (("K_T_Pa_per_m", "K_T"), ("K_R_Pa_per_m", "K_R")):
        k = r[key]
        out.append(row(f"{name} at {tag}, corrected (GPa/m)", _gpa(k), f"{paper / 1e9:.0f}",
                       f"same order: {lo / 1e9:.0f}–{hi / 1e9:.0f}",
                       None if k is None else at_most(lo, k) and at_most(k, hi), "{:.0f}"))
        k = r[key.replace("_Pa_per_m", "_input_section_Pa_per_m")]
        out.append(row(f"{name} at {tag}, input section as the paper (GPa/m)", _gpa(k),
                       f"{paper / 1e9:.0f}", "–", None, "{:.0f}"))
    ratio = r["K_R_over_K_T"]
    out.append(row(f"K_R / K_T at {tag}", ratio, "≈ 1", "±10 % (σ ≥ 5 MPa)",
                   None if ratio is None or r["stress_Pa"] < 5e6 else near(ratio, 1.0, 0.10),
                   "{:.3f}"))
    for key, basis in (("energy_norm_band", "corrected"),
                       ("energy_norm_band_input_section", "input section")):
        e = r[key]
        ok = None if e is None or r["stress_Pa"] < 5e6 or basis != "corrected" else near(e, 1.0, 0.02)
        out.append(row(f"√(R²+T²) at {tag}, {basis}", e, "≈ 1",
                       "±2 % (σ ≥ 5 MPa)" if basis == "corrected" else "–", ok, "{:.3f}"))
    out.append(row(f"K_inc at {tag} (GPa/m)", _gpa(r["K_inc_Pa_per_m"]), "–", "–", None,
                   "{:.0f}"))
    for side in ("T", "R"):
        q = r[f"K_{side}_over_static"]
        out.append(row(f"dynamic / static (K_{side} / K_inc) at {tag}", q, "> 1", "> 1",
                       None if q is None else q > 1, "{:.2f}"))
    return out


def series_rows(s):
    out = []
    for r in s.get("frequency_series", []):
        tag = f"{r['stress_Pa'] / 1e6:g} MPa, {r['frequency_Hz'] / 1e3:g} kHz"
        for side in ("T", "R"):
            out.append(row(f"K_{side} / K_inc at {tag}", r[f"K_{side}_over_K_inc"], "–", "–", None,
                           "{:.2f}"))
    # a linear-elastic joint is expected to tend to its static stiffness at low frequency
    for stress in sorted({r["stress_Pa"] for r in s.get("frequency_series", [])}):
        rows = [r for r in s["frequency_series"] if r["stress_Pa"] == stress]
        low = min(rows, key=lambda r: r["frequency_Hz"])
        for side in ("T", "R"):
            q = low[f"K_{side}_over_K_inc"]
            out.append(row(f"K_{side} / K_inc at the lowest frequency ({low['frequency_Hz'] / 1e3:g}"
                           f" kHz), {stress / 1e6:g} MPa", q, "→ 1 (theory)", "±15 %",
                           near(q, 1.0, 0.15), "{:.2f}"))
        # why the band fit may miss: the DDT inverted at the peak bin alone, and how far an
        # error of 0.01 in the ratio moves it there (docs/ddt.md, "One frequency at a time")
        for side in ("T", "R"):
            q = low.get(f"K_{side}_at_peak_over_K_inc")
            out.append(row(f"K_{side} at the input's spectral peak alone / K_inc, lowest frequency"
                           f" ({low['frequency_Hz'] / 1e3:g} kHz), {stress / 1e6:g} MPa", q,
                           "→ 1 (theory)", "±15 %", None if q is None else near(q, 1.0, 0.15),
                           "{:.2f}"))
            sens = low.get(f"K_{side}_at_peak_sensitivity")
            out.append(row(f"change of K_{side} for 0.01 in \\|{side}\\| at that peak, "
                           f"{stress / 1e6:g} MPa (%)", None if sens is None else abs(sens),
                           "–", "–", None, "{:.0f}"))
    return out


def claim_rows(s):
    reproducing = s.get("static_definitions_with_dynamic_above", [])
    return [text_row("static definitions for which dynamic > static at every stress",
                     ", ".join(reproducing) if reproducing else "none",
                     "dynamic > static", "one of " + ", ".join(STATIC_DEFINITIONS),
                     "K_inc" in reproducing)]


def energy_rows(path):
    """The budget of pipeline/joint_energy.py: what the plane-P DDT misses."""
    if not os.path.exists(path):
        return []
    with open(path) as handle:
        rows = json.load(handle)["rows"]
    out = []
    for r in rows:
        t = r["total"]
        out.append(text_row(f"energy budget at {r['stress_Pa'] / 1e6:g} MPa: plane P + non-planar "
                            "+ horizontal = sum",
                            f"{t['plane']:.3f} + {t['non_planar']:.3f} + {t['horizontal']:.3f} = "
                            f"{t['sum']:.3f}", "≈ 1", "sum ±2 %", near(t["sum"], 1.0, 0.02)))
    return out


def joint_rows(summary_path, compress, runs):
    if not os.path.exists(summary_path):
        return [row("joint chain (K_T, K_R, energy, dynamic/static)", None, "Figs. 16–21", "–",
                    None)]
    with open(summary_path) as handle:
        s = json.load(handle)
    rows = [r for stress in s["rows"] for r in stress_rows(stress)]
    rows += series_rows(s)
    rows += claim_rows(s)
    rows += energy_rows(os.path.join(os.path.dirname(os.path.dirname(summary_path)), "energy",
                                     "energy.json"))
    for name, ok in s["checks"].items():
        rows.append(text_row(f"check: {name.replace('_', ' ')}", "yes" if ok else "no", "–", "–",
                             ok))
    c = compress.get("bpm", {})
    rise = c.get("stiffness_rise_1_120MPa")
    rows.append(row("static tangent stiffness rise 1 → 120 MPa", rise, "rises", "≥ 10×",
                    None if rise is None else at_most(10, rise), "{:.1f}×"))
    n = c.get("compression_points")
    rows.append(row("compression points (0.5–120 MPa)", n, "–", "≥ 30",
                    None if n is None else at_most(30, n), "{:.0f}"))
    k_ni, fit = c.get("bandis_K_ni"), c.get("bandis_rms_relative")
    rows.append(row("Bandis fit K_ni (GPa/m)", _gpa(k_ni), "–", "–", None, "{:.1f}"))
    rows.append(row("Bandis fit V_m (µm)", None if c.get("bandis_V_m") is None
                    else 1e6 * c["bandis_V_m"], "–", "–", None, "{:.2f}"))
    rows.append(row("Bandis fit rms residual / rms closure", fit, "–", "–", None, "{:.3f}"))
    wall = runs.get(("joint_compress", "bpm"))
    rows.append(row("joint compression wall time (s)", wall, "–", "< 600 s",
                    None if wall is None else wall < 600, "{:.0f}"))
    series = s.get("wave_series_wall_time_s")
    rows.append(row("six-stress wave series wall time (s)", series, "–", "< 300 s",
                    None if series is None else series < 300, "{:.0f}"))
    return rows
