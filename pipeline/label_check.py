"""Values that become file and folder names must keep distinct names, checked before any rule runs.

A stress is saved as `<label>MPa.bin` at 0.01 MPa (joint_params.stress_label, as `compress`
mode joint names its states) and a frequency runs in `<label>kHz/` (study_params.frequency_label,
6 significant digits). Two values with one label would share one file: the second run would
overwrite the first, and a later stage would read a state or a trace of the other value under
this one's name, with exit 0. So they are refused, naming the key, its values and the shared name.
"""


def refuse_shared_labels(key, values, label, unit_name=""):
    """Raise ValueError when two of `values` (config key `key`) have the same label."""
    seen = {}
    for value in values:
        name = label(value)
        if name in seen:
            raise ValueError(f"{key} = {list(values)}: {seen[name]:g} and {value:g} share the name "
                             f"{name}{unit_name}; allowed: values whose names differ")
        seen[name] = value


def check_distinct_labels(config, stress_label, frequency_label):
    """The config's stresses and frequencies that name states, traces and folders."""
    joint = config["joint"]
    refuse_shared_labels("waves.frequencies_Hz", config["waves"]["frequencies_Hz"],
                         frequency_label)
    refuse_shared_labels("joint.stresses_Pa", joint["stresses_Pa"], stress_label, "MPa")
    # the compression saves a state at every wave stress and every required one (a wave
    # stress may be required too: the same state)
    saved = sorted(set(joint["stresses_Pa"]) | set(joint["compression"].get("required_Pa", [])))
    refuse_shared_labels("joint.compression.required_Pa (with joint.stresses_Pa)", saved,
                         stress_label, "MPa")
    refuse_shared_labels("joint.frequency_series.frequencies_Hz",
                         joint["frequency_series"]["frequencies_Hz"], frequency_label)
