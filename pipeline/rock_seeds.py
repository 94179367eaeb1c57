#!/usr/bin/python3
"""The rock's realization scatter (docs/genesis.md#realization-scatter): the summary of
`snakemake rock_seeds`, and the check of its config keys (made when the target is asked for).

  rock_seeds.py OUT.json OUT.md LOSS_THRESHOLD N CASE SEED PACKING_REPORT UNIAXIAL_RESULT
                WAVES_1..WAVES_N [CASE ...]

Each group of 4 + N names one rock: the kind bpm packing's case, its seed, the packing report
(report.json), its uniaxial result (result.json) and the waves (waves.json) of its P runs at the
resolution study's N frequencies. For every case the summary lists its rocks by seed with N,
bonds, coordination, porosity, E, nu, c_p at each frequency and what the resolution study's
summary makes of them (resolution_summary.py, the same functions): the mean c_p over the
measurable frequencies, the dispersion and lambda/d at LOSS_THRESHOLD; and the mean and sample
standard deviation of each. It reads only those files, and writes both outputs through a
temporary file, so a refusal leaves neither.
"""
import json
import math
import sys

from resolution_summary import speed_and_loss_crossing
from stage_runner import write_json_atomic, write_text_atomic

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


def label(frequency_Hz):
    return f"{frequency_Hz / 1000:g}kHz"


def rock_row(case, seed, packing_path, uniaxial_path, waves_paths, threshold):
    """One rock's numbers; units: the keys' suffixes (m/s, Pa) or 1."""
    values = {"packing": (packing_path, load(packing_path)),
              "uniaxial": (uniaxial_path, metrics(load(uniaxial_path)))}
    row = {"case": case, "seed": seed}
    for key, where, name, _ in QUANTITIES:
        row[key] = read_number(*values[where], name)
    runs = []
    for path in waves_paths:
        waves = load(path)
        ratios = waves.get("amplitude_ratio")
        if not isinstance(ratios, list) or not ratios:
            raise SummaryError(f"{path}: 'amplitude_ratio' = {ratios!r} (allowed: a list of numbers)")
        runs.append({"frequency_Hz": read_number(path, waves, "frequency_Hz"),
                     "c_p_xcorr_m_s": read_number(path, waves, "speed_xcorr_m_s"),
                     "c_p_peak_m_s": read_number(path, waves, "speed_peak_m_s"),
                     "loss": 1.0 - read_number(path, {"last": ratios[-1]}, "last")})
    radius = read_number(packing_path, values["packing"][1], "mean_radius_m")
    speed_runs, c_p_mean, _, lod, status = speed_and_loss_crossing(runs, "c_p", radius, threshold)
    row["frequencies_Hz"] = [r["frequency_Hz"] for r in runs]
    for r in runs:
        row[f"c_p_xcorr_{label(r['frequency_Hz'])}_m_s"] = r["c_p_xcorr_m_s"]
    row["c_p_mean_m_s"] = c_p_mean
    row["dispersion"] = speed_runs[-1]["c_p_xcorr_m_s"] / speed_runs[0]["c_p_xcorr_m_s"] - 1.0
    row["dispersion_frequencies_Hz"] = [speed_runs[0]["frequency_Hz"], speed_runs[-1]["frequency_Hz"]]
    if not math.isfinite(lod):
        raise SummaryError(f"{case} seed {seed} ({packing_path}): lambda/d at the loss "
                           f"{threshold:g} is not defined: {status}")
    row["lambda_over_d_at_threshold"] = lod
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
        group = 4 + n_waves
        if n_waves < 1 or len(argv) < 4 + group or (len(argv) - 4) % group:
            raise ValueError
    except (IndexError, ValueError):
        sys.exit(__doc__)
    out_json, out_md, rest = argv[0], argv[1], argv[4:]
    try:
        rows = []
        for k in range(0, len(rest), group):
            case, seed, packing_path, uniaxial_path, *waves_paths = rest[k:k + group]
            rows.append(rock_row(case, int(seed), packing_path, uniaxial_path, waves_paths,
                                 threshold))
        summary = summarize(rows, threshold)
    except SummaryError as err:
        sys.exit(f"rock_seeds: {err}")
    write_json_atomic(out_json, summary)
    write_text_atomic(out_md, markdown(summary))


if __name__ == "__main__":
    main(sys.argv[1:])
