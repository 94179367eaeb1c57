#!/usr/bin/python3
"""Figure 9: joint closure under normal stress, its tangent stiffness and the contacts.

From compress mode joint's result.json: closure (the joint's share of the top-strip
displacement, bpm/joint_compress.hpp), the static tangent stiffness d sigma / d closure, and
the number of joint contacts in compression (all, and past the hardening overlap).
"""
from joint_compress_data import parse  # sets the Agg backend first

import matplotlib.pyplot as plt  # noqa: E402


def main():
    result, out = parse(__doc__)
    pts = result["points"]
    s = [p["stress_Pa"] / 1e6 for p in pts]
    fig, (left, mid, right) = plt.subplots(1, 3, figsize=(12, 3.8))
    left.plot([p["closure_m"] * 1e3 for p in pts], s, "o-")
    left.set_xlabel("closure (mm)")
    left.set_ylabel("normal stress (MPa)")
    left.set_title("stress against closure")
    mid.semilogy(s, [max(p["tangent_stiffness_Pa_per_m"], 1.0) / 1e9 for p in pts], "o-")
    mid.set_xlabel("normal stress (MPa)")
    mid.set_ylabel("tangent stiffness (GPa/m)")
    mid.set_title("static tangent stiffness")
    right.plot(s, [p["joint_contacts"] for p in pts], "o-", label="in compression")
    right.plot(s, [p["second_branch_contacts"] for p in pts], "s--", label="past d_radius r_min")
    right.set_xlabel("normal stress (MPa)")
    right.set_ylabel("joint contacts")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=150)


if __name__ == "__main__":
    main()
