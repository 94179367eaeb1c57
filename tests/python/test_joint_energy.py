"""The energy budget of pipeline/joint_energy.py on records whose shares are known."""
import json
import struct

import numpy as np
import pytest

import joint_energy

C_P, F, DT = 4000.0, 15e3, 1e-7
HEIGHTS = [0.006, 0.5, 0.8]  # input, reflected, transmitted sections (m)
JOINT = 0.65


def ricker(t, t0):
    a = (np.pi * F * (t - t0)) ** 2
    return (1 - 2 * a) * np.exp(-a)


def write(path, channels, n):
    names = list(channels)
    meta = {"names": names, "t0_s": 0.0, "dt_s": DT,
            "meta": {"joint_height_m": JOINT,
                     "sections": [{"probe_height_m": h, "ball_ids": list(range(5))}
                                  for h in HEIGHTS]}}
    text = json.dumps(meta).encode()
    payload = struct.pack("<Q", len(text)) + text + b"".join(
        np.asarray(channels[k], dtype="<f8").tobytes() for k in names)
    header = struct.pack("<8sIIQQQQ", b"BPMTRACE", 1, 48, len(names), n, len(payload), 0)
    path.write_bytes(header + payload)


def records(t, transmitted, reflected, wiggle=0.0, shear=0.0):
    """Intact and jointed records: a plane pulse passing every section; the joint scales the
    transmitted pulse, adds a reflected one, and optionally a probe-to-probe wiggle and v_x."""
    t_in = 1.5 / F
    arrive = lambda h: t_in + (h - HEIGHTS[0]) / C_P
    back = t_in + (2 * JOINT - HEIGHTS[0] - HEIGHTS[1]) / C_P
    intact, joint = {}, {}
    for s, h in enumerate(HEIGHTS):
        for k in range(5):
            sign = 1 if k % 2 else -1
            v = ricker(t, arrive(h))
            intact[f"s{s}p{k}_vy"], intact[f"s{s}p{k}_vx"] = v, 0 * t
            if s == 2:
                jv = transmitted * v + wiggle * sign * v
                jx = shear * sign * v
            elif s == 1:
                jv, jx = v + reflected * ricker(t, back), 0 * t
            else:
                jv, jx = v, 0 * t
            joint[f"s{s}p{k}_vy"], joint[f"s{s}p{k}_vx"] = jv, jx
    return intact, joint


@pytest.mark.parametrize("wiggle, shear", [(0.0, 0.0), (0.2, 0.0), (0.0, 0.3)])
def test_budget_splits_known_shares(tmp_path, wiggle, shear):
    n = 6000
    t = np.arange(n) * DT
    intact, joint = records(t, 0.8, 0.6, wiggle, shear)
    write(tmp_path / "i.bin", intact, n)
    write(tmp_path / "j.bin", joint, n)
    b = joint_energy.budget(tmp_path / "j.bin", tmp_path / "i.bin", C_P, F)
    # the pulse is inside its window: shares are the squared amplitudes, to the few 1e-4
    # of the Ricker's energy outside 1.8 periods
    tol = 2e-3
    # five probes alternate in sign (-, +, -, +, -): their mean keeps -1/5 of the wiggle w,
    # so plane = (0.8 - w/5)^2, and the probes' mean square less it is w^2 (1 - 1/25)
    assert b["transmitted"]["plane"] == pytest.approx((0.8 - wiggle / 5) ** 2, abs=tol)
    assert b["reflected"]["plane"] == pytest.approx(0.36, abs=tol)
    assert b["transmitted"]["non_planar"] == pytest.approx(wiggle ** 2 * 24 / 25, abs=tol)
    assert b["transmitted"]["horizontal"] == pytest.approx(shear ** 2, abs=tol)


def test_refuses_a_file_that_is_not_a_trace(tmp_path):
    (tmp_path / "x.bin").write_bytes(b"NOTTRACE" + bytes(60))
    with pytest.raises(ValueError, match="not a version-1 BPMTRACE"):
        joint_energy.load_traces(tmp_path / "x.bin")


def test_a_record_that_ends_inside_a_window_is_refused(tmp_path):
    """The transmitted pulse peaks at the top section at 0.30 ms and its window closes 0.9
    periods later, at 0.36 ms: a 0.3 ms record holds only part of it (or none, 0 / 0)."""
    n = 3000
    t = np.arange(n) * DT
    intact, joint = records(t, 0.8, 0.6)
    write(tmp_path / "i.bin", intact, n)
    write(tmp_path / "j.bin", joint, n)
    with pytest.raises(ValueError, match=r"the transmitted window, .* is not inside the record"):
        joint_energy.budget(tmp_path / "j.bin", tmp_path / "i.bin", C_P, F)
