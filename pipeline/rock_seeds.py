#!/usr/bin/python3
"""The rock's realization scatter (docs/genesis.md#realization-scatter): the summary of
`snakemake rock_seeds`, and the check of its config keys (made when the target is asked for).

  rock_seeds.py OUT.json OUT.md LOSS_THRESHOLD N CASE SEED PACKING_REPORT UNIAXIAL_RESULT
                INJECT_1..INJECT_N WAVES_1..WAVES_N [CASE ...]

Each group of 4 + 2 N names one rock: the kind bpm packing's case, its seed, the packing report
(report.json), its uniaxial result (result.json), and the inject parameters (params.json) and
waves (waves.json) of its P runs at the resolution study's N frequencies. For every case the
summary lists its rocks by seed with N, bonds, coordination, porosity, E, nu, c_p at each
frequency and what the resolution study's summary makes of the runs (resolution_summary.summarise
itself): the mean c_p over the measurable frequencies, the dispersion and lambda/d at
LOSS_THRESHOLD; and the mean and sample standard deviation of each. It reads only those files, and writes both outputs through a
temporary file, so a refusal leaves neither.
"""
import json
import math
import sys

from resolution_summary import summarise
from stage_runner import write_json_atomic, write_text_atomic
from study_params import frequency_label

# (key in the output, where it is read, name there, unit)
QUANTITIES = [
    ("n_particles", "packing", "n_particles", "1"),
    ("n_bonds", "packing", "n_bonds", "1"),
    ("coordination_number", "packing", "coordination_number", "1"),
    ("porosity_vessel", "packing", "porosity_vessel", "1"),
    ("E_secant_Pa", "uniaxial", "E_secant_mean", "Pa"),
    ("E_tangent_Pa", "uniaxial", "E_tangent_mean", "Pa"),
    ("poisson_ratio", "uniaxial", "poisson_ratio", "1"),
]


class SummaryError(Exception):
    pass


def check_rock_seeds(config):
    """The cross-key check the schema cannot express: each seed rebuilds a rock other than the
    study's own, so a seed equal to a kind bpm packing's own seed is refused, naming both. Made
    only when `rock_seeds` is asked for: the main job does not read the key, and a study whose
    rock has another seed runs."""
    seeds = config.get("rock_seeds", {}).get("seeds", [])
    for case, pack in config["packings"].items():
        if pack.get("kind") != "bpm" or not pack.get("enabled", True):
            continue
        own = pack.get("seed", 1)
        if own in seeds:
            raise ValueError(f"rock_seeds.seeds = {seeds}: holds {own}, the seed of "
                             f"packings.{case} itself (allowed: seeds other than {own})")


def read_number(path, values, name):
    value = values.get(name)
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        raise SummaryError(f"{path}: '{name}' = {value!r} (allowed: a finite number)")
    return float(value)


def load(path):
    try:
        with open(path) as handle:
            data = json.load(handle)
    except (OSError, ValueError) as err:
        raise SummaryError(f"{path}: cannot be read as JSON ({err})")
    if not isinstance(data, dict):
        raise SummaryError(f"{path}: not a JSON object")
    return data


def metrics(data):
    return {m.get("name"): m.get("value") for m in data.get("metrics", [])}


def rock_row(case, seed, packing_path, uniaxial_path, inject_paths, waves_paths, threshold):
    """One rock's numbers; units: the keys' suffixes (m/s, Pa) or 1."""
    report = load(packing_path)
    values = {"packing": (packing_path, report),
              "uniaxial": (uniaxial_path, metrics(load(uniaxial_path)))}
    row = {"case": case, "seed": seed}
    for key, where, name, _ in QUANTITIES:
        row[key] = read_number(*values[where], name)
    try:
        waves = summarise({"case": case, "kind": "bpm", "loss_threshold": threshold}, report,
                          [load(p) for p in inject_paths], [load(p) for p in waves_paths])
    except (KeyError, IndexError, TypeError, ValueError, ZeroDivisionError) as err:
        raise SummaryError(f"{case} seed {seed}: its P runs cannot be summarised "
                           f"({type(err).__name__} {err}; {waves_paths[0]} ...)")
    row["frequencies_Hz"] = [r["frequency_Hz"] for r in waves["runs"]]
    for r in waves["runs"]:
        f = frequency_label(r["frequency_Hz"])
        row[f"c_p_xcorr_{f}_m_s"] = read_number(f"{case} seed {seed}, waves at {f}", r,
                                                "c_p_xcorr_m_s")
    row["dispersion_frequencies_Hz"] = waves["dispersion_frequencies_Hz"]
    for key in ("c_p_mean_m_s", "dispersion", "lambda_over_d_at_threshold"):
        value = waves[key]
        if value is None or not math.isfinite(value):
            why = waves["lambda_over_d_status"] if key.startswith("lambda") else "not a number"
            raise SummaryError(f"{case} seed {seed} ({waves_paths[0]} ...): {key} at the loss "
                               f"{threshold:g} is not defined: {why}")
        row[key] = value
    return row


def mean_sd(values):
    """Mean and sample standard deviation (n - 1)."""
    n = len(values)
    mean = sum(values) / n
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))


def summarize(rows, threshold):
    cases = {}
    for row in rows:
        cases.setdefault(row["case"], []).append(row)
    out = {}
    for case, group in cases.items():
        seeds = [r["seed"] for r in group]
        if len(set(seeds)) != len(seeds):
            raise SummaryError(f"case {case}: seed given twice in {seeds}")
        if len(group) < 2:
            raise SummaryError(f"case {case}: one rock (seed {seeds[0]}) has no scatter; "
                               "give at least two seeds")
        sets = sorted({tuple(r["frequencies_Hz"]) for r in group})
        if len(sets) != 1 or len(set(sets[0])) != len(sets[0]):
            raise SummaryError(f"case {case}: the rocks' waves are at the frequencies "
                               f"{[list(s) for s in sets]} Hz (allowed: one set, each once)")
        group.sort(key=lambda r: r["seed"])
        numeric = [k for k, v in group[0].items() if isinstance(v, (int, float)) and k != "seed"]
        stats = {}
        for key in numeric:
            mean, sd = mean_sd([r[key] for r in group])
            stats[key] = {"mean": mean, "sd": sd,
                          "sd_over_mean": sd / abs(mean) if mean else None}
        out[case] = {"frequencies_Hz": list(sets[0]), "loss_threshold": threshold, "rocks": group,
                     "stats": stats}
    return out


def columns(threshold):
    """(header, key, scale, format) of the table."""
    return [("N", "n_particles", 1, ".0f"), ("bonds", "n_bonds", 1, ".0f"),
            ("coordination", "coordination_number", 1, ".3f"),
            ("porosity (vessel, %)", "porosity_vessel", 100, ".2f"),
            ("E secant (GPa)", "E_secant_Pa", 1e-9, ".2f"), ("ν", "poisson_ratio", 1, ".4f"),
            ("c_p mean (m/s)", "c_p_mean_m_s", 1, ".0f"), ("dispersion (%)", "dispersion", 100, "+.2f"),
            (f"λ/d at {100 * threshold:g} % loss", "lambda_over_d_at_threshold", 1, ".1f")]


def markdown(summary):
    lines = ["# The rock's realization scatter", "",
             "Each kind bpm packing rebuilt with other seeds and given the study's uniaxial test "
             "and P runs (docs/genesis.md#realization-scatter). c_p mean, dispersion and λ/d as "
             "the resolution study's summary defines them (resolution_summary.py); sd: the sample "
             "standard deviation.", ""]
    for case, s in summary.items():
        cols = columns(s["loss_threshold"])
        lines += [f"## {case}", "", "| seed | " + " | ".join(c[0] for c in cols) + " |",
                  "|---" * (len(cols) + 1) + "|"]
        for r in s["rocks"]:
            cells = [format(r[key] * scale, fmt) for _, key, scale, fmt in cols]
            lines.append(f"| {r['seed']} | " + " | ".join(cells) + " |")
        st = s["stats"]
        cells = [f"{format(st[key]['mean'] * scale, fmt)} ± {format(st[key]['sd'] * scale, fmt.lstrip('+'))}"
                 for _, key, scale, fmt in cols]
        lines += ["| mean ± sd | " + " | ".join(cells) + " |", ""]
        lines += [f"E secant varies by {100 * st['E_secant_Pa']['sd_over_mean']:.1f} % and ν by "
                  f"{100 * st['poisson_ratio']['sd_over_mean']:.1f} % (sd / mean) over "
                  f"{len(s['rocks'])} rocks.", ""]
    return "\n".join(lines)


def main(argv):
    try:
        threshold, n_waves = float(argv[2]), int(argv[3])
        group = 4 + 2 * n_waves
        if n_waves < 1 or len(argv) < 4 + group or (len(argv) - 4) % group:
            raise ValueError
    except (IndexError, ValueError):
        sys.exit(__doc__)
    out_json, out_md, rest = argv[0], argv[1], argv[4:]
    try:
        rows = []
        for k in range(0, len(rest), group):
            case, seed, packing_path, uniaxial_path, *runs = rest[k:k + group]
            rows.append(rock_row(case, int(seed), packing_path, uniaxial_path, runs[:n_waves],
                                 runs[n_waves:], threshold))
        summary = summarize(rows, threshold)
    except SummaryError as err:
        sys.exit(f"rock_seeds: {err}")
    write_json_atomic(out_json, summary)
    write_text_atomic(out_md, markdown(summary))


if __name__ == "__main__":
    main(sys.argv[1:])
