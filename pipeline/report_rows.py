"""Rows of the reproduction report's tables: reproduced value, paper value, tolerance, verdict."""
import sys

# A value on the edge of its band passes. The distance to the target is computed with a
# subtraction and a division that each round, so at the edge it can come out a few units in
# the last place above the tolerance (34773 * 1.02 / 34773 - 1 = 0.02 + 1.7e-17); allow 8 ulp.
ROUND_OFF = 8 * sys.float_info.epsilon


def row(name, value, paper, tolerance, ok, fmt="{:.4g}"):
    shown = "not run" if value is None else fmt.format(value)
    verdict = "–" if value is None or ok is None else ("pass" if ok else "FAIL")
    return {"name": name, "value": shown, "paper": paper, "tolerance": tolerance,
            "verdict": verdict}


def text_row(name, text, paper, tolerance, ok):
    """A row whose reproduced value is a word, not a number (None: not run)."""
    verdict = "–" if text is None or ok is None else ("pass" if ok else "FAIL")
    return {"name": name, "value": "not run" if text is None else text, "paper": paper,
            "tolerance": tolerance, "verdict": verdict}


def within(value, target, rel):
    """|value / target - 1| <= rel (None: not run)."""
    return None if value is None else abs(value / target - 1.0) <= rel + ROUND_OFF


def near(value, target, tol):
    """|value - target| <= tol, an absolute band (None: not run)."""
    if value is None:
        return None
    return abs(value - target) <= tol + ROUND_OFF * max(abs(target), abs(value), tol)


def at_most(value, limit):
    """value <= limit (None: not run)."""
    return None if value is None else value <= limit + ROUND_OFF * abs(limit)
