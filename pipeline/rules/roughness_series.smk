# The roughness study's frequency series (docs/roughness_study.md#frequencies): at the stresses
# of joint.frequency_series, every joint's P wave at each of its other frequencies, from the
# states the 15 kHz runs settled (the joint's own and the flat joint's intact one), so that
# K_T / K_inc is seen against wavelength at a fixed contact spacing. Included after
# roughness.smk; on when roughness.frequency_series is.
ROUGH_SERIES_RUNS = [(s, f) for s, f in SERIES_RUNS] if ROUGH_SERIES else []
ROUGH_SERIES_DIR = f"{ROUGH_DIR}/series"


def roughness_series_files(joint, stage, name):
    return [f"{ROUGH_SERIES_DIR}/{stage}/{joint}/{s}/{f}/{name}" for s, f in ROUGH_SERIES_RUNS]


# a rough joint's wave run at a series stress: roughness_inject's, keeping its settled state
rule roughness_inject_keep:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{ROUGH_DIR}/compress/{{rough}}/states/{{jstress}}MPa.bin",
        reference=f"{ROUGH_DIR}/inject/flat/{{jstress}}/settled_reference.bin",
        speeds=joint_speeds_input,
        **flat_record(f"{ROUGH_DIR}/inject/flat/{{jstress}}"),
    output:
        **roughness_inject_outputs("{rough}", settled=True),
    wildcard_constraints:
        jstress="|".join(re.escape(s) for s in ROUGH_SERIES_STRESS) or "NONE",
    log:
        f"{ROUGH_DIR}/inject/{{rough}}/{{jstress}}/log",
    params:
        static=lambda w: roughness_params.inject_static(config, w.jstress),
        fallback_speeds=[JOINT["c_p_m_s"], JOINT["c_s_m_s"]],
    threads: ROUGH_THREADS
    resources:
        mem_mb=2000,
        runtime=30,
    run:
        roughness_inject_run(input, output, params, log[0], threads, wildcards.rough,
                             wildcards.jstress,
                             ["--reference-settled", "--settled-state", output.settled,
                              *shared_reference_args(input)])


def series_flat_record(w):
    """A rough joint's series run shares the flat joint's of the same stress and frequency."""
    if w.rjoint == roughness_params.FLAT:
        return {}
    return flat_record(f"{ROUGH_SERIES_DIR}/inject/flat/{w.jstress}/{w.sfreq}")


rule roughness_series_inject:
    input:
        unpack(series_flat_record),
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{ROUGH_DIR}/inject/{{rjoint}}/{{jstress}}/settled.bin",
        reference=f"{ROUGH_DIR}/inject/flat/{{jstress}}/settled_reference.bin",
        speeds=joint_speeds_input,
    output:
        summary=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/summary.json",
        traces=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/traces.bin",
        reference=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/reference.bin",
        snapshots=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/snapshots.json",
        params=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/params.json",
        run=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/run.json",
    log:
        f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/log",
    params:
        static=lambda w: roughness_params.inject_static(config, w.jstress,
                                                             series_frequency(w.sfreq)),
        fallback_speeds=[JOINT["c_p_m_s"], JOINT["c_s_m_s"]],
    threads: ROUGH_THREADS
    resources:
        mem_mb=2000,
        runtime=30,
    run:
        roughness_inject_run(input, output, params, log[0], threads,
                             wildcards.rjoint, f"{wildcards.jstress}/{wildcards.sfreq}",
                             ["--from-settled", *(shared_reference_args(input)
                                                  if wildcards.rjoint != roughness_params.FLAT
                                                  else [])],
                             stage="roughness_series_inject")


rule roughness_series_extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/traces.bin",
        reference=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/reference.bin",
        summary=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/summary.json",
        inject_params=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/params.json",
    output:
        waves=f"{ROUGH_SERIES_DIR}/waves/{{rjoint}}/{{jstress}}/{{sfreq}}/waves.json",
        params=f"{ROUGH_SERIES_DIR}/waves/{{rjoint}}/{{jstress}}/{{sfreq}}/params.json",
        run=f"{ROUGH_SERIES_DIR}/waves/{{rjoint}}/{{jstress}}/{{sfreq}}/run.json",
    log:
        f"{ROUGH_SERIES_DIR}/waves/{{rjoint}}/{{jstress}}/{{sfreq}}/log",
    params:
        static=lambda w: study_params.joint_extract_static(config, series_frequency(w.sfreq)),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        roughness_extract_run(input, output, params.static, log[0], threads,
                              "roughness_series_waves",
                              f"{wildcards.rjoint}/{wildcards.jstress}/{wildcards.sfreq}")


rule roughness_series_fit:
    input:
        exe=os.path.join(BIN, "fit-ddt"),
        waves=f"{ROUGH_SERIES_DIR}/waves/{{rjoint}}/{{jstress}}/{{sfreq}}/waves.json",
        summary=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/summary.json",
        inject_params=f"{ROUGH_SERIES_DIR}/inject/{{rjoint}}/{{jstress}}/{{sfreq}}/params.json",
    output:
        ddt=f"{ROUGH_SERIES_DIR}/ddt/{{rjoint}}/{{jstress}}/{{sfreq}}/ddt.json",
        params=f"{ROUGH_SERIES_DIR}/ddt/{{rjoint}}/{{jstress}}/{{sfreq}}/params.json",
        run=f"{ROUGH_SERIES_DIR}/ddt/{{rjoint}}/{{jstress}}/{{sfreq}}/run.json",
    log:
        f"{ROUGH_SERIES_DIR}/ddt/{{rjoint}}/{{jstress}}/{{sfreq}}/log",
    params:
        band_fraction=JOINT["band_fraction"],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        roughness_fit_run(input, output, params.band_fraction, log[0], threads,
                          "roughness_series_ddt",
                          f"{wildcards.rjoint}/{wildcards.jstress}/{wildcards.sfreq}")
