"""The joints of the roughness study (pipeline/rules/roughness.smk, docs/roughness_study.md):
their labels and the parameters each joint's stages are given."""
from study_params import joint_compress_params, joint_inject_static

FLAT = "flat"  # the paper's straight cut: the study's baseline, and its one intact run


def joint_label(hurst, offset_m, seed):
    """H0.7-off3mm-seed2: the joint's folder name under each stage."""
    return f"H{hurst:g}-off{offset_m * 1e3:g}mm-seed{seed}"


def rough_joints(config):
    """(label, hurst, offset_m, seed) of every self-affine joint, Hurst exponent slowest."""
    r = config["roughness"]
    return [(joint_label(h, o, s), h, o, s)
            for h in r["hurst"] for o in r["upper_offsets_m"] for s in r["seeds"]]


def joint_labels(config):
    return [FLAT] + [j[0] for j in rough_joints(config)]


def profile_of(config, label):
    """The cut's profile object of a rough joint (kernels/include/bpm/build/joint_profile.hpp)."""
    r = config["roughness"]
    _, hurst, offset, seed = next(j for j in rough_joints(config) if j[0] == label)
    return {"kind": "self_affine", "hurst": hurst, "rms_height_m": r["rms_height_m"],
            "longest_wavelength_m": r["longest_wavelength_m"],
            "shortest_wavelength_m": r["shortest_wavelength_m"], "seed": seed}, offset


def compress_params(config, label):
    """compress mode joint parameters of one joint: the joint chain's cut and schedule, with
    the study's profile, offset and number of increments, the column balance at the wave
    stresses (docs/roughness_study.md#balanced-states-short-transitions), and without the
    shear probe: the study reports no K_s (docs/joint_shear.md#the-static-shear-probe)."""
    p = joint_compress_params(config)
    p["compression"]["n_increments"] = config["roughness"]["n_increments"]
    p["compression"]["required_balance_Pa"] = config["roughness"]["required_balance_Pa"]
    p["compression"]["shear_probe"] = False
    cut = {k: v for k, v in p["joint"].items() if k not in ("profile", "upper_offset_m")}
    if label == FLAT:
        cut["profile"] = {"kind": "flat"}  # the paper's cut, with the ball-surface report
    else:
        cut["profile"], cut["upper_offset_m"] = profile_of(config, label)
    p["joint"] = cut
    return p


def inject_static(config, label, frequency_Hz=None):
    """The config's share of a study wave run's parameters: the joint chain's, with the
    study's shorter transition rounds, which its balanced states allow
    (docs/roughness_study.md#balanced-states-short-transitions)."""
    p = joint_inject_static(config, label, frequency_Hz)
    r = config["roughness"]
    p["transition"] |= {"steps_per_stage": r["transition_steps_per_stage"],
                        "decay_steps": r["transition_decay_steps"]}
    return p


def joint_of(config, label):
    """What the report and the database say about a joint."""
    if label == FLAT:
        return {"joint": label, "kind": "flat", "hurst": None, "upper_offset_m": 0.0, "seed": None}
    _, hurst, offset, seed = next(j for j in rough_joints(config) if j[0] == label)
    return {"joint": label, "kind": "self_affine", "hurst": hurst, "upper_offset_m": offset,
            "seed": seed}
