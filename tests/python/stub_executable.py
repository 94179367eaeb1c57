#!/usr/bin/python3
"""Stand-in for the three C++ executables, for testing the pipeline's plumbing fast.

Installed under the names packing, dynamic-inject and extract-waves; it
behaves by the name it is called as. It honours the same command-line and
output contract (required params fields, a top-level "metrics" list in every
JSON result) but does no mechanics: its numbers are simple closed forms, and its
probe records one Ricker pulse passing the sections at a closed-form speed.
"""
import json
import math
import os
import struct
import sys

REQUIRED = {
    "packing": ["kind", "width_m", "height_m", "radius_m", "kn_N_per_m", "ks_N_per_m",
                "rho_ball_kg_m3", "friction", "bond_normal_strength_N",
                "bond_shear_strength_N", "strip_depth_m"],
    "dynamic-inject": ["frequency_Hz", "amplitude_m_s", "shift_periods", "dt_s", "duration_s",
                       "sections_m", "probes_per_section", "absorb_cp_m_s", "absorb_cs_m_s",
                       "record_every"],
    "extract-waves": ["mode", "speed_sections", "reference_section"],
}


def stub_speed(inject):
    """The stand-in's P speed: slight dispersion so the figure has a visible trend."""
    return inject["absorb_cp_m_s"] * (1 - 0.01 * inject["frequency_Hz"] / 40000)


def write_traces(path, params):
    """A BPMTRACE file (pipeline/bpm_traces.py) whose probes record one Ricker pulse passing
    every section at the stand-in's speed; the parameters ride along in the metadata."""
    f, c = params["frequency_Hz"], stub_speed(params)
    dt = params["dt_s"] * params["record_every"]
    n = int(params["duration_s"] / dt)
    names, channels, sections = [], [], []
    for s, h in enumerate(params["sections_m"]):
        t0 = params["shift_periods"] / f + h / c
        a2 = [(math.pi * f * ((k + 0.5) * dt - t0)) ** 2 for k in range(n)]
        pulse = [params["amplitude_m_s"] * (1 - 2 * a) * math.exp(-a) for a in a2]
        for p in range(params["probes_per_section"]):
            names += [f"s{s}p{p}_vy", f"s{s}p{p}_vx"]
            channels += [pulse, [0.0] * n]
        sections.append({"height_m": h, "probe_height_m": h,
                         "ball_ids": list(range(params["probes_per_section"]))})
    meta = {"names": names, "t0_s": 0.5 * dt, "dt_s": dt,
            "meta": {"sections": sections, "frequency_Hz": f, "stub_params": params}}
    text = json.dumps(meta).encode()
    payload = struct.pack("<Q", len(text)) + text + b"".join(
        struct.pack(f"<{n}d", *ch) for ch in channels)
    with open(path + ".tmp", "wb") as handle:  # the checksum is left 0: a stand-in's file
        handle.write(struct.pack("<8sIIQQQQ", b"BPMTRACE", 1, 48, len(names), n,
                                 len(payload), 0) + payload)
    os.replace(path + ".tmp", path)


def read_traces_params(path):
    with open(path, "rb") as handle:
        raw = handle.read()
    (length,) = struct.unpack_from("<Q", raw, 48)
    return json.loads(raw[56:56 + length])["meta"]["stub_params"]


def options(argv):
    pairs = dict(zip(argv[::2], argv[1::2]))
    return {key.lstrip("-"): value for key, value in pairs.items()}


def write_json(path, obj):
    with open(path + ".tmp", "w") as handle:
        json.dump(obj, handle)
    os.replace(path + ".tmp", path)


def main():
    name = os.path.basename(sys.argv[0])
    opts = options(sys.argv[1:])
    with open(opts["params"]) as handle:
        params = json.load(handle)
    required = REQUIRED[name]
    if name == "packing" and params.get("kind") == "bpm":
        # genesis keys (kernels/include/bpm/build/genesis.hpp) instead of one radius
        required = [f for f in required if f != "radius_m"] + [
            "genesis", "radius_min_m", "radius_max_m", "isotropic_stress_Pa", "bond_gap_m",
            "floater_contacts", "equilibrium_ratio", "seed"]
    for field in required:
        if field not in params:
            sys.exit(f"error: params field '{field}' is missing")
    print(f"{name}: stub run", file=sys.stderr)

    if name == "packing":
        p = params
        if p["kind"] == "bpm":
            # no analytic speed: the pipeline measures it in a calibration run
            r = 0.5 * (p["radius_min_m"] + p["radius_max_m"])
            porosity_key = "initial_porosity" if p["genesis"] == "radius_scaling" else "porosity"
            if porosity_key not in p:
                sys.exit(f"error: params field '{porosity_key}' is missing")
            n = int((1 - p[porosity_key]) * p["width_m"] * p["height_m"] / (math.pi * r * r))
            with open(opts["out"], "w") as handle:
                json.dump(p, handle)
            write_json(opts["report"], {
                "n_particles": n, "n_contacts": 2 * n, "porosity": p[porosity_key],
                "rho_continuum_kg_m3": 2700.0, "mean_radius_m": r,
                "metrics": [{"name": "n_particles", "value": n, "unit": "1"}]})
            return
        if p["kind"] == "rectangular":
            c_p = math.sqrt(4 * p["kn_N_per_m"] / (math.pi * p["rho_ball_kg_m3"]))
        else:
            c_p = math.sqrt((9 * p["kn_N_per_m"] + 3 * p["ks_N_per_m"])
                            / (2 * math.pi * p["rho_ball_kg_m3"]))
        n = int(p["width_m"] * p["height_m"] / (2 * p["radius_m"]) ** 2)
        with open(opts["out"], "w") as handle:
            json.dump(p, handle)
        write_json(opts["report"], {
            "n_particles": n, "n_contacts": 2 * n, "porosity": 0.2,
            "rho_continuum_kg_m3": 2700.0, "c_p_analytic_m_s": c_p,
            "mean_radius_m": p["radius_m"],
            "metrics": [{"name": "n_particles", "value": n, "unit": "1"},
                        {"name": "c_p_analytic", "value": c_p, "unit": "m/s"}]})
    elif name == "dynamic-inject":
        with open(opts["state"]) as handle:
            json.load(handle)
        write_traces(opts["traces"], params)
        steps = params["duration_s"] / params["dt_s"]
        write_json(opts["summary"], {"metrics": [
            {"name": "steps", "value": steps, "unit": "1"},
            {"name": "wall_time", "value": 0.01, "unit": "s"}]})
    else:
        inject = read_traces_params(opts["traces"])
        c_p = stub_speed(inject)
        sections = inject["sections_m"]
        # Loss grows with frequency, so lambda/d at 5 % loss is defined.
        loss = 0.05 * inject["frequency_Hz"] / 40000
        write_json(opts["out"], {
            "sections_m": sections,
            "arrival_peak_s": [s / c_p for s in sections],
            "arrival_xcorr_s": [s / c_p for s in sections],
            "peak_amplitude_m_s": [inject["amplitude_m_s"]] * len(sections),
            "amplitude_ratio": [1.0 - loss * k / (len(sections) - 1)
                                for k in range(len(sections))],
            "speed_peak_m_s": c_p, "speed_xcorr_m_s": c_p,
            "metrics": [{"name": "c_p_peak", "value": c_p, "unit": "m/s"},
                        {"name": "c_p_xcorr", "value": c_p * 1.001, "unit": "m/s"},
                        {"name": "amplitude_loss_1_5", "value": loss, "unit": "1"}]})


if __name__ == "__main__":
    main()
