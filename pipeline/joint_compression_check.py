"""Cross-key limits of `joint.compression`, checked before any rule runs.

`compress` mode joint enforces them too (JointCompressParams::from_json in
kernels/src/scenarios/joint_compress.cpp), but only once its job runs, after the joint's
packing, and it names the keys of the params file the pipeline generated (the wave stresses,
for one, reach it as required_Pa). Here each limit is refused in the config's own terms.
tests/python/test_joint_compression_tie.py holds the two codes to the same limits: each case
just beyond a limit must be refused by both, and each case on it passed by both.
"""


def check_joint_compression(config):
    joint = config["joint"]
    c = joint["compression"]

    def require(key, value, low, high, low_name, high_name):
        if not low <= value <= high:
            raise ValueError(f"joint.{key} = {value:g} is outside the allowed range "
                             f"[{low_name} = {low:g}, {high_name} = {high:g}]")

    if "stress_min_Pa" not in c or "stress_max_Pa" not in c:
        return  # the schema's defaults fill them in the pipeline
    lo, hi = c["stress_min_Pa"], c["stress_max_Pa"]
    require("compression.stress_max_Pa", hi, lo, 1e10, "stress_min_Pa", "the schema's maximum")
    # the wave stresses and the required ones are points of the schedule
    for key, values in (("stresses_Pa", joint["stresses_Pa"]),
                        ("compression.required_Pa", c.get("required_Pa", []))):
        for value in values:
            require(key, value, lo, hi, "compression.stress_min_Pa", "compression.stress_max_Pa")
    if "probe_stress_Pa" in c:  # the probe unloads by it from the smallest stress
        require("compression.probe_stress_Pa", c["probe_stress_Pa"], 0.0, 0.5 * lo, "0",
                "half of compression.stress_min_Pa")
    ratio = c.get("equilibrium_ratio")
    required = c.get("required_equilibrium_ratio", ratio)
    if ratio is not None and required is not None:
        require("compression.required_equilibrium_ratio", required, 1e-9, ratio, "1e-9",
                "compression.equilibrium_ratio")
        if "probe_equilibrium_ratio" in c:
            require("compression.probe_equilibrium_ratio", c["probe_equilibrium_ratio"], 1e-10,
                    required, "1e-10", "compression.required_equilibrium_ratio")
    if "required_balance_Pa" in c:
        require("compression.required_balance_Pa", c["required_balance_Pa"], 0.0, hi, "0",
                "compression.stress_max_Pa")
    gauge = c.get("gauge_half_length_m")
    if gauge is not None and "gauge_band_half_width_m" in c:
        require("compression.gauge_band_half_width_m", c["gauge_band_half_width_m"], 0.0, gauge,
                "0", "compression.gauge_half_length_m")
    depth = c.get("probe_depth_m", 0.0)
    if gauge is not None and depth != 0:  # 0: the whole specimen
        require("compression.probe_depth_m", depth, 2 * gauge, 100.0,
                "twice compression.gauge_half_length_m", "100 (or 0, the whole specimen)")
