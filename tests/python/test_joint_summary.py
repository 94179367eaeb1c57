"""The joint summary's static side (pipeline/joint_summary.py): the static stiffnesses beside
a wave run are those of the compression at the wave's stress, never of another stress."""
import pytest

import joint_summary
import study_params


def compress(stresses):
    return {"points": [{"stress_Pa": s, "tangent_stiffness_Pa_per_m": 1e12 + s * 1e4,
                        "tangent_stiffness_fit_Pa_per_m": 1e12 + s * 2e4} for s in stresses],
            "incremental": [{"stress_Pa": 5e6, "K_inc_Pa_per_m": 3e12, "noise_change": 0.01}]}


def test_static_stiffness_at_the_wave_stress():
    row = joint_summary.static_at(compress([1e6, 5e6, 25e6]), 5e6)
    assert row["static_stress_Pa"] == 5e6
    assert row["static_tangent_Pa_per_m"] == 1e12 + 5e6 * 1e4
    assert row["K_inc_Pa_per_m"] == 3e12


def test_a_wave_stress_the_compression_did_not_reach_is_refused():
    with pytest.raises(ValueError, match=r"no point at the wave stress 1.75e\+07 Pa \(nearest "
                                         r"2.5e\+07 Pa\)"):
        joint_summary.static_at(compress([1e6, 5e6, 25e6]), 17.5e6)


def test_a_compression_without_points_is_refused_too():
    with pytest.raises(ValueError, match=r"no point at the wave stress 5e\+06 Pa \(nearest none\)"):
        joint_summary.static_at(compress([]), 5e6)


@pytest.mark.parametrize("stress_Pa, label", [
    (17.5e6, "17.5"), (1.004e6, "1"), (1.2e8, "120"),
    # halves go away from zero, as std::round in compress's state names (not to the even one)
    (1.005e6, "1.01"), (2.5e4, "0.03"), (1.025e6, "1.03"),
])
def test_stress_label_names_states_as_compress_does(stress_Pa, label):
    assert study_params.stress_label(stress_Pa) == label
