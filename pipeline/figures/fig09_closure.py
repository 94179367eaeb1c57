#!/usr/bin/python3
"""Figure 9: joint closure under normal stress, its static stiffness and the joint contacts.

From compress mode joint's result.json (kernels/include/bpm/scenarios/joint_compress.hpp):
(a) stress against closure: over the gauge across the joint and over the whole specimen (both
    the jointed run's shortening less the intact run's, from the first stress), with the Bandis
    hyperbola compress fitted to the gauge closure;
(b) the tangent stiffness: the local cubic fit of the gauge closure against ln sigma, K_inc of
    the +-probes at the wave stresses, and the finite differences of the whole-specimen closure
    (noisy: only its positive points can be drawn on a log axis; the others are counted);
(c) the joint contacts in compression, all and past the hardening overlap.
"""
from joint_compress_data import pairs, parse, plain_ticks, positive, run, save  # Agg backend first

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

UM, MPA, GPA = 1e6, 1e-6, 1e-9  # m -> um, Pa -> MPa, Pa/m -> GPa/m


def bandis_closure_m(stress_Pa, K_ni_Pa_per_m, V_m_m):
    """Bandis delta(sigma) - delta(sigma_first): the quantity compress fitted."""
    delta = V_m_m * stress_Pa / (K_ni_Pa_per_m * V_m_m + stress_Pa)
    return delta - delta[0]


def draw_closure(ax, result):
    pts = result["points"]
    s = [p["stress_Pa"] * MPA for p in pts]
    ax.plot([p["closure_gauge_m"] * UM for p in pts], s, "o", ms=4,
            label=f"gauge (+-{result['gauge']['half_length_m'] * 1e3:g} mm)")
    ax.plot([p["closure_m"] * UM for p in pts], s, "s", ms=3, mfc="none", color="0.4",
            label="whole specimen")
    b = result["bandis"]
    stress = np.geomspace(pts[0]["stress_Pa"], pts[-1]["stress_Pa"], 200)
    ax.plot(bandis_closure_m(stress, b["K_ni_Pa_per_m"], b["V_m_m"]) * UM, stress * MPA, "-",
            color="tab:red", label=f"Bandis: K_ni {b['K_ni_Pa_per_m'] * GPA:.3g} GPa/m, "
            f"V_m {b['V_m_m'] * UM:.3g} um,\nrms residual {b['rms_residual_m'] * UM:.2g} um "
            f"({100 * b['rms_relative']:.1f} %)")
    ax.set_xlabel("closure from the first stress (um)")
    ax.set_ylabel("normal stress (MPa)")
    ax.set_title("(a) stress against closure", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")


def draw_tangents(ax, result):
    pts, inc = result["points"], result.get("incremental", [])
    s = [p["stress_Pa"] * MPA for p in pts]
    fit = [positive(p["tangent_stiffness_fit_Pa_per_m"]) for p in pts]
    ax.plot(*pairs(s, [None if k is None else k * GPA for k in fit]), "o-", ms=4,
            label="local fit (gauge)")
    xs, ys = pairs([r["stress_Pa"] * MPA for r in inc],
                   [positive(r["K_inc_Pa_per_m"]) for r in inc])
    ax.plot(xs, [k * GPA for k in ys], "D", ms=6, color="tab:red", label="K_inc (+-probe)")
    fd = [positive(p["tangent_stiffness_Pa_per_m"]) for p in pts]
    dropped = sum(k is None for k in fd)
    ax.plot(*pairs(s, [None if k is None else k * GPA for k in fd]), "x", ms=4, color="0.5",
            label=f"finite differences (whole specimen),\n{dropped} of {len(fd)} points "
            "not positive, not drawn")
    ax.set_xscale("log")
    plain_ticks(ax.xaxis)
    ax.set_yscale("log")
    ax.set_xlabel("normal stress (MPa)")
    ax.set_ylabel("tangent stiffness (GPa/m)")
    ax.set_title("(b) tangent: cubic fit of gauge closure vs ln sigma,\n7 points around each",
                 fontsize=9)
    ax.legend(fontsize=7, loc="upper left")


def draw_contacts(ax, result):
    pts = result["points"]
    s = [p["stress_Pa"] * MPA for p in pts]
    ax.plot(s, [p["joint_contacts"] for p in pts], "o-", ms=4, label="in compression")
    ax.plot(s, [p["second_branch_contacts"] for p in pts], "s--", ms=4,
            label="past d_radius r_min")
    ax.set_xscale("log")
    plain_ticks(ax.xaxis)
    ax.set_xlabel("normal stress (MPa)")
    ax.set_ylabel("joint contacts")
    ax.set_title("(c) joint contacts", fontsize=9)
    ax.legend(fontsize=7)


def main():
    result, out = parse(__doc__)
    fig, (left, mid, right) = plt.subplots(1, 3, figsize=(14, 4.4))
    draw_closure(left, result)
    draw_tangents(mid, result)
    draw_contacts(right, result)
    fig.tight_layout()
    save(fig, out)


if __name__ == "__main__":
    run(main)
