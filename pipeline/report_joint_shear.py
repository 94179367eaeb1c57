"""The report's shear section: the joint's K_s from S waves beside the static shear probe and K_n
(docs/joint_shear.md), one table row per stress. The paper names shear waves as its next step and
gives no K_s, so the only verdicts are the two the P rows have: K_R and K_T agree within 10 %,
and √(R²+T²) is within 2 % of 1, from 5 MPa up."""
import json
import os

from report_rows import near, row

COLUMNS = (("c_s_m_s", "c_s (m/s)", 1.0, "{:.0f}"),
           ("K_s_T_Pa_per_m", "K_s from T", 1e-9, "{:.0f}"),
           ("K_s_R_Pa_per_m", "K_s from R", 1e-9, "{:.0f}"),
           ("K_s_inc_Pa_per_m", "static K_s,inc", 1e-9, "{:.0f}"),
           ("K_n_T_Pa_per_m", "K_n from T (P)", 1e-9, "{:.0f}"),
           ("K_n_inc_Pa_per_m", "static K_inc (P)", 1e-9, "{:.0f}"),
           ("K_s_T_over_K_s_inc", "K_s(T) / K_s,inc", 1.0, "{:.3f}"),
           ("K_s_R_over_K_s_inc", "K_s(R) / K_s,inc", 1.0, "{:.3f}"),
           ("K_s_over_K_n_T", "K_s / K_n (T)", 1.0, "{:.3f}"),
           ("K_s_over_K_n_inc", "K_s,inc / K_inc", 1.0, "{:.3f}"))


def _cell(value, scale, fmt):
    return "–" if value is None else fmt.format(value * scale)


def verdict_rows(r):
    """The two checks of one stress, judged from 5 MPa up."""
    tag = f"{r['stress_Pa'] / 1e6:g} MPa"
    checked = r["stress_Pa"] >= 5e6
    ratio, e = r["K_s_R_over_K_s_T"], r["energy_norm_band"]
    return [row(f"K_s from R / from T at {tag}", ratio, "≈ 1", "±10 % (σ ≥ 5 MPa)",
                near(ratio, 1.0, 0.10) if checked and ratio is not None else None, "{:.3f}"),
            row(f"S √(R²+T²) at {tag}", e, "≈ 1", "±2 % (σ ≥ 5 MPa)",
                near(e, 1.0, 0.02) if checked and e is not None else None, "{:.3f}")]


def shear_rows(summary_path):
    """The verdict rows of the shear summary, or none when the S runs are off."""
    if not os.path.exists(summary_path):
        return []
    with open(summary_path) as handle:
        s = json.load(handle)
    return [q for r in s["rows"] for q in verdict_rows(r)]


def shear_table(summary_path):
    """Markdown lines: one row per stress (stiffness in GPa/m), or none without the S runs."""
    if not os.path.exists(summary_path):
        return []
    with open(summary_path) as handle:
        s = json.load(handle)
    lines = ["| σ (MPa) | " + " | ".join(name for _, name, _, _ in COLUMNS) + " |",
             "|---" * (len(COLUMNS) + 1) + "|"]
    for r in s["rows"]:
        cells = [_cell(r[key], scale, fmt) for key, _, scale, fmt in COLUMNS]
        lines.append(f"| {r['stress_Pa'] / 1e6:g} | " + " | ".join(cells) + " |")
    return lines
