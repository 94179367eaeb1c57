"""The report's shear rows: the joint's K_s from S waves beside the static shear probe and K_n
(docs/joint_shear.md). The paper names shear waves as its next step and gives no K_s, so the
only verdicts are the two the P rows have: K_R and K_T agree, and the energy balances."""
import json
import os

from report_rows import near, row


def _gpa(k):
    return None if k is None else k / 1e9


def stress_rows(r):
    tag = f"{r['stress_Pa'] / 1e6:g} MPa"
    checked = r["stress_Pa"] >= 5e6
    out = [row(f"c_s of the intact run at {tag} (m/s)", r["c_s_m_s"], "–", "–", None, "{:.0f}")]
    for key, name in (("K_s_T_Pa_per_m", "K_s from T"), ("K_s_R_Pa_per_m", "K_s from R"),
                      ("K_s_inc_Pa_per_m", "static K_s,inc"), ("K_n_T_Pa_per_m", "K_n from T (P)"),
                      ("K_n_inc_Pa_per_m", "static K_inc (P)")):
        out.append(row(f"{name} at {tag} (GPa/m)", _gpa(r[key]), "–", "–", None, "{:.0f}"))
    ratio = r["K_s_R_over_K_s_T"]
    out.append(row(f"K_s from R / from T at {tag}", ratio, "≈ 1", "±10 % (σ ≥ 5 MPa)",
                   near(ratio, 1.0, 0.10) if checked and ratio is not None else None, "{:.3f}"))
    e = r["energy_norm_band"]
    out.append(row(f"S √(R²+T²) at {tag}", e, "≈ 1", "±2 % (σ ≥ 5 MPa)",
                   near(e, 1.0, 0.02) if checked and e is not None else None, "{:.3f}"))
    for key, name in (("K_s_T_over_K_s_inc", "K_s from T / K_s,inc"),
                      ("K_s_R_over_K_s_inc", "K_s from R / K_s,inc"),
                      ("K_s_over_K_n_T", "K_s / K_n, from T"),
                      ("K_s_over_K_n_inc", "K_s,inc / K_inc")):
        out.append(row(f"{name} at {tag}", r[key], "–", "–", None, "{:.3f}"))
    return out


def shear_rows(summary_path):
    """Rows of the shear summary, or none when the S runs are off."""
    if not os.path.exists(summary_path):
        return []
    with open(summary_path) as handle:
        s = json.load(handle)
    return [q for r in s["rows"] for q in stress_rows(r)]
