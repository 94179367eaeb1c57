#!/usr/bin/python3
"""The rock's realization scatter (docs/genesis.md#realization-scatter): the summary of
`snakemake rock_seeds`, and the check of its config keys (made when the target is asked for).

  rock_seeds.py OUT.json OUT.md CASE SEED PACKING_REPORT UNIAXIAL_RESULT WAVES [CASE SEED ...]

Each group of five names one rock: the kind bpm packing's case, its seed, the packing report
(results/<name>/.../report.json), its uniaxial result (result.json) and the waves of its P run
at rock_seeds.frequency_Hz (waves.json). For every case the summary lists its rocks by seed
with N, bonds, coordination, porosity, E, nu and c_p, and their mean and sample standard
deviation. It reads only those files, and writes both outputs through a temporary file, so a
refusal leaves neither.
"""
import json
import math
import sys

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
    ("c_p_peak_m_s", "waves", "c_p_peak", "m/s"),
    ("c_p_xcorr_m_s", "waves", "c_p_xcorr", "m/s"),
]


class SummaryError(Exception):
    pass


def check_rock_seeds(config):
    """The cross-key checks the schema cannot express: each seed rebuilds a rock other than the
    study's own, so a seed equal to a kind bpm packing's own seed is refused, naming both; and
    the own rock's waves at rock_seeds.frequency_Hz come from the resolution study, so that
    frequency must be one of waves.frequencies_Hz. Made only when `rock_seeds` is asked for:
    the main job does not read these keys, and a study of other frequencies or seeds runs."""
    seeds = config.get("rock_seeds", {}).get("seeds", [])
    f, study = config.get("rock_seeds", {}).get("frequency_Hz"), config["waves"]["frequencies_Hz"]
    if f is not None and f not in study:
        raise ValueError(f"rock_seeds.frequency_Hz = {f}: not one of waves.frequencies_Hz "
                         f"(allowed: {', '.join(f'{x:g}' for x in study)})")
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


def values_of(where, data):
    """The packing report's numbers are top-level keys; the uniaxial result's and the waves'
    are metrics."""
    if where == "packing":
        return data
    return {m.get("name"): m.get("value") for m in data.get("metrics", [])}


def rock_row(case, seed, packing_path, uniaxial_path, waves_path):
    sources = {}
    for key, path in (("packing", packing_path), ("uniaxial", uniaxial_path), ("waves", waves_path)):
        try:
            with open(path) as handle:
                sources[key] = (path, json.load(handle))
        except (OSError, ValueError) as err:
            raise SummaryError(f"{path}: cannot be read as JSON ({err})")
        if not isinstance(sources[key][1], dict):
            raise SummaryError(f"{path}: not a JSON object")
    row = {"case": case, "seed": seed,
           "frequency_Hz": read_number(waves_path, sources["waves"][1], "frequency_Hz")}
    for key, where, name, _ in QUANTITIES:
        path, data = sources[where]
        row[key] = read_number(path, values_of(where, data), name)
    return row


def mean_sd(values):
    """Mean and sample standard deviation (n - 1)."""
    n = len(values)
    mean = sum(values) / n
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))


def summarize(rows):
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
        frequencies = sorted({r["frequency_Hz"] for r in group})
        if len(frequencies) != 1:
            raise SummaryError(f"case {case}: the waves are at different frequencies "
                               f"{frequencies} Hz (allowed: one)")
        group.sort(key=lambda r: r["seed"])
        stats = {}
        for key, _, _, unit in QUANTITIES:
            mean, sd = mean_sd([r[key] for r in group])
            stats[key] = {"mean": mean, "sd": sd, "sd_over_mean": sd / mean, "unit": unit}
        out[case] = {"frequency_Hz": frequencies[0], "rocks": group, "stats": stats}
    return out


def markdown(summary):
    lines = ["# The rock's realization scatter", "",
             "Each kind bpm packing rebuilt with other seeds and given the study's uniaxial test "
             "(docs/genesis.md#realization-scatter). sd: the sample standard deviation.", ""]
    for case, s in summary.items():
        khz = f"{s['frequency_Hz'] / 1e3:g} kHz"
        lines += [f"## {case}", "",
                  "| seed | N | bonds | coordination | porosity (vessel, %) | E secant (GPa) "
                  f"| E tangent (GPa) | ν | c_p at {khz}, peak (m/s) | c_p, xcorr (m/s) |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in s["rocks"]:
            lines.append(f"| {r['seed']} | {r['n_particles']:.0f} | {r['n_bonds']:.0f} | "
                         f"{r['coordination_number']:.3f} | {100 * r['porosity_vessel']:.2f} | "
                         f"{r['E_secant_Pa'] / 1e9:.2f} | {r['E_tangent_Pa'] / 1e9:.2f} | "
                         f"{r['poisson_ratio']:.4f} | {r['c_p_peak_m_s']:.0f} | "
                         f"{r['c_p_xcorr_m_s']:.0f} |")
        st = s["stats"]
        lines.append(
            f"| mean ± sd | {st['n_particles']['mean']:.0f} ± {st['n_particles']['sd']:.1f} | "
            f"{st['n_bonds']['mean']:.0f} ± {st['n_bonds']['sd']:.0f} | "
            f"{st['coordination_number']['mean']:.3f} ± {st['coordination_number']['sd']:.3f} | "
            f"{100 * st['porosity_vessel']['mean']:.2f} ± {100 * st['porosity_vessel']['sd']:.2f} | "
            f"{st['E_secant_Pa']['mean'] / 1e9:.2f} ± {st['E_secant_Pa']['sd'] / 1e9:.2f} | "
            f"{st['E_tangent_Pa']['mean'] / 1e9:.2f} ± {st['E_tangent_Pa']['sd'] / 1e9:.2f} | "
            f"{st['poisson_ratio']['mean']:.4f} ± {st['poisson_ratio']['sd']:.4f} | "
            f"{st['c_p_peak_m_s']['mean']:.0f} ± {st['c_p_peak_m_s']['sd']:.0f} | "
            f"{st['c_p_xcorr_m_s']['mean']:.0f} ± {st['c_p_xcorr_m_s']['sd']:.0f} |")
        lines += ["", f"E secant varies by {100 * st['E_secant_Pa']['sd_over_mean']:.1f} %, ν "
                  f"by {100 * st['poisson_ratio']['sd_over_mean']:.1f} % and c_p (peak) by "
                  f"{100 * st['c_p_peak_m_s']['sd_over_mean']:.1f} % (sd / mean) over "
                  f"{len(s['rocks'])} rocks.", ""]
    return "\n".join(lines)


def main(argv):
    if len(argv) < 7 or (len(argv) - 2) % 5:
        sys.exit(__doc__)
    out_json, out_md, rest = argv[0], argv[1], argv[2:]
    try:
        rows = []
        for k in range(0, len(rest), 5):
            case, seed, packing_path, uniaxial_path, waves_path = rest[k:k + 5]
            rows.append(rock_row(case, int(seed), packing_path, uniaxial_path, waves_path))
        summary = summarize(rows)
    except SummaryError as err:
        sys.exit(f"rock_seeds: {err}")
    write_json_atomic(out_json, summary)
    write_text_atomic(out_md, markdown(summary))


if __name__ == "__main__":
    main(sys.argv[1:])
