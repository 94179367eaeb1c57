"""What every golden law table shares: the paper's ball radius, a timestep,
and how one case is written. A law's generator (laws/<name>.py) computes its
outputs from the law's formulas; a case records the inputs and outputs.
"""
R_MIN = 6.65e-4  # m, the paper's ball radius
DT = 5e-8        # s


def case(what, law, p, overlap, shear_rate=0.0, fs_in=0.0, bonded_in=False,
         r_min=R_MIN, dt=DT, **more_inputs):
    """One case of `law`. Laws that read more than the common inputs take them
    as keyword arguments (named as in the table, e.g. normal_rate_m_s) and
    return a fourth item, a dict of their further outputs."""
    out = law(p, overlap, r_min, shear_rate, dt, fs_in, bonded_in, **more_inputs)
    fn, fs, bonded = out[:3]
    row = {"what": what, "overlap_m": overlap, "r_min_m": r_min,
           "shear_rate_m_s": shear_rate, "dt_s": dt, "shear_force_in_N": fs_in,
           "bonded_in": bonded_in, **more_inputs, "normal_force_N": fn, "shear_force_N": fs,
           "bonded": bonded}
    if len(out) > 3:
        row.update(out[3])
    return row
