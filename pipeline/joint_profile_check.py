"""Config-stage checks of a joint profile (joint.cut.profile, joint.cut.upper_offset_m) that the
schema cannot express because they depend on the joint's width: the same limits the cut enforces
(kernels/src/build/joint_profile_params.cpp, docs/joint_profiles.md), refused before any rule runs."""
import math

from label_check import refuse_shared_labels


def _fail(key, value, allowed):
    raise ValueError(f"joint.cut.{key} = {value} is outside the allowed range ({allowed})")


def _check_sines(profile, width):
    waves = profile.get("wavelengths_m", [])
    if not waves:
        raise ValueError("joint.cut.profile.wavelengths_m is required for kind sines")
    for key in ("amplitudes_m", "phases_rad"):
        if key in profile and len(profile[key]) != len(waves):
            raise ValueError(f"joint.cut.profile.{key} has {len(profile[key])} values for "
                             f"{len(waves)} wavelengths_m")
    if "amplitudes_m" not in profile:
        raise ValueError("joint.cut.profile.amplitudes_m is required for kind sines")
    for w in waves:
        if w > width:
            _fail("profile.wavelengths_m", w, f"each in (0, joint.width_m = {width}]")


def _check_self_affine(profile, width):
    for key in ("hurst", "rms_height_m", "longest_wavelength_m", "shortest_wavelength_m", "seed"):
        if key not in profile:
            raise ValueError(f"joint.cut.profile.{key} is required for kind self_affine")
    _check_band("joint.cut.profile", profile, width)


def _check_band(where, keys, width):
    """A self-affine band's cut-offs: the longest at most the width, the shortest below it."""
    longest, shortest = keys["longest_wavelength_m"], keys["shortest_wavelength_m"]
    allowed = "is outside the allowed range"
    if longest > width:
        raise ValueError(f"{where}.longest_wavelength_m = {longest} {allowed} "
                         f"((0, joint.width_m = {width}])")
    if shortest > longest:
        raise ValueError(f"{where}.shortest_wavelength_m = {shortest} {allowed} "
                         f"(at most longest_wavelength_m = {longest})")


def _check_file(profile, width):
    path = profile.get("path")
    if not path:
        raise ValueError("joint.cut.profile.path is required for kind file")
    try:
        lines = open(path, encoding="utf-8").read().splitlines()
    except OSError as e:
        raise ValueError(f"joint.cut.profile.path = {path}: cannot read it ({e.strerror})")
    xs = []
    for number, line in enumerate(lines, 1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        try:
            x, _z = (float(v) for v in text.split()[:2])
        except ValueError:
            raise ValueError(f"{path}:{number}: expected two numbers x_m z_m, got {text!r}")
        if not math.isfinite(x) or (xs and x <= xs[-1]):
            raise ValueError(f"{path}:{number}: x = {x} does not increase strictly "
                             f"(previous x = {xs[-1] if xs else None})")
        xs.append(x)
    if not xs or xs[0] > 0.0 or xs[-1] < width:
        raise ValueError(f"{path}: x covers [{xs[0] if xs else None}, {xs[-1] if xs else None}], "
                         f"not the joint's width [0, {width}]")


CHECKS = {"flat": lambda profile, width: None, "sines": _check_sines,
          "self_affine": _check_self_affine, "file": _check_file}


def check_joint_profile(config):
    """Raise ValueError naming the key when the joint's profile cannot be cut at its width."""
    joint = config["joint"]
    cut, width = joint["cut"], joint["width_m"]
    profile = cut.get("profile")
    if profile is not None:
        CHECKS[profile["kind"]](profile, width)
    if "upper_offset_m" in cut:
        offset = cut["upper_offset_m"]
        if profile is None:
            raise ValueError("joint.cut.upper_offset_m shifts a joint.cut.profile, and none is given")
        if not abs(offset) <= width:
            _fail("upper_offset_m", offset, f"[-{width}, {width}], the joint's width")


def check_roughness(config):
    """Raise ValueError naming the key when the roughness study's profiles cannot be cut at the
    joint's width (docs/roughness_study.md#bad-input); the schema checks H in (0, 1)."""
    r, width = config["roughness"], config["joint"]["width_m"]

    def fail(key, value, allowed):
        raise ValueError(f"roughness.{key} = {value} is outside the allowed range ({allowed})")

    _check_band("roughness", r, width)
    if r["rms_height_m"] > width:
        fail("rms_height_m", r["rms_height_m"], f"(0, joint.width_m = {width}]")
    for offset in r["upper_offsets_m"]:
        if not abs(offset) <= width:
            fail("upper_offsets_m", offset, f"each in [-{width}, {width}], the joint's width")
    # each joint's folder is named by its label (pipeline/roughness_params.py)
    for key, label in (("hurst", lambda v: f"{v:g}"), ("upper_offsets_m", lambda v: f"{v * 1e3:g}"),
                       ("seeds", str)):
        refuse_shared_labels(f"roughness.{key}", r[key], label)
