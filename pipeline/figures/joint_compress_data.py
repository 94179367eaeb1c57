"""Shared command lines, input reading and output of the joint figures.

Two contracts (pipeline/rules/joint.smk):
  static figures (Figs. 6, 8, 9, 10a, 10b): --compress <joint-dir>/compress/result.json --out <png>
  wave figures (Figs. 16-21b): --joint-dir <joint-dir> --summary <joint-dir>/summary/summary.json
                               --out <png>
A missing or unreadable input, or one without a field the figure needs (a result written before
that field existed), ends the script with one line on stderr and exit status 1, not a traceback.
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display on CI machines

from figure_output import save_png  # noqa: E402


def refuse(message):
    """One line on stderr and exit status 1: the log of a failed rule stays readable."""
    sys.exit(f"{os.path.basename(sys.argv[0])}: {message}")


def load_json(path):
    try:
        with open(path) as handle:
            return json.load(handle)
    except OSError as e:
        refuse(f"cannot read {path}: {e.strerror or e}")
    except ValueError as e:  # json.JSONDecodeError, and bad UTF-8
        refuse(f"{path} is not JSON: {e}")


def static_args(description, extra=()):
    """The static contract's arguments; `extra`: (flag, help) of optional ones."""
    ap = argparse.ArgumentParser(description=description.splitlines()[0])
    ap.add_argument("--compress", required=True, help="compress mode joint result.json")
    ap.add_argument("--out", required=True)
    for flag, text in extra:
        ap.add_argument(flag, help=text)
    return ap.parse_args()


def parse(description):
    """(the result.json, the output path) from --compress and --out."""
    a = static_args(description)
    return load_json(a.compress), a.out


def wave_args(description):
    """(the joint summary, the arguments) of the wave contract."""
    ap = argparse.ArgumentParser(description=description.splitlines()[0])
    ap.add_argument("--joint-dir", required=True, help="<results>/joint")
    ap.add_argument("--summary", required=True, help="<joint-dir>/summary/summary.json")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    return load_json(a.summary), a


def run(main):
    """Run a figure's main; a field missing from its input is refused in one line."""
    try:
        main()
    except KeyError as e:
        refuse(f"the input has no field {e} (written by an older version of its stage? "
               "re-run the stage)")


def positive(value):
    """The value if it is a finite positive number, else None (0 marks 'undefined')."""
    if value is None or not math.isfinite(value) or value <= 0:
        return None
    return value


def pairs(xs, ys):
    """(x, y) lists without the points whose y is None (a log axis cannot show them)."""
    kept = [(x, y) for x, y in zip(xs, ys) if y is not None]
    return [x for x, _ in kept], [y for _, y in kept]


def plain_ticks(axis, values=None):
    """Log-axis labels as plain numbers (1, 10, 100; or the given values) instead of 10^k."""
    from matplotlib.ticker import FormatStrFormatter, NullFormatter
    if values is not None:
        axis.set_ticks(sorted(set(values)))
        axis.set_minor_formatter(NullFormatter())
    axis.set_major_formatter(FormatStrFormatter("%g"))


def save(fig, out, dpi=150):
    """The figure as a PNG at `dpi`, written atomically (figure_output.save_png)."""
    save_png(fig, out, dpi=dpi)
