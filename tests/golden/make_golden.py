#!/usr/bin/env python3
"""Writes the golden force tables tests/golden/<law>.json, one per contact law.

Each law's table is computed by its own generator, laws/<law>.py (a function
table()), from the formulas written in the law's header comment
(kernels/include/bpm/laws/<law>.hpp), independently of the C++ kernel.

The C++ evaluates the same formulas in IEEE double precision, but not always
in the same association order (e.g. kn*(d_ki*U* + ...) against
d_ki*kn*U* + ...), so values may differ in the last bits: the driver
compares with a relative tolerance of 1e-12.

Usage:  make_golden.py           write the tables next to this script
        make_golden.py --check   exit 1 if a written table is out of date
"""
import importlib
import json
import math
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))


def tables():
    """Every generator under laws/, in name order."""
    for path in sorted((HERE / "laws").glob("*.py")):
        yield importlib.import_module(f"laws.{path.stem}").table


def text_of(table):
    for c in table["cases"]:
        for key, v in c.items():
            if isinstance(v, float) and not math.isfinite(v):
                raise ValueError(f"{table['law']}: {key} = {v} is not finite")
    return json.dumps(table, indent=1) + "\n"


def main(argv):
    check = "--check" in argv
    stale = []
    for make in tables():
        table = make()
        path = HERE / f"{table['law']}.json"
        text = text_of(table)
        if check:
            if not path.exists() or path.read_text() != text:
                stale.append(path.name)
        else:
            path.write_text(text)
    if stale:
        print("out of date: " + ", ".join(stale) + " (run make_golden.py)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
