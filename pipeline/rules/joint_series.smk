# The frequency series (Fig. 21b): the joint wave chain (inject, extract, fit) at the series'
# frequencies other than the main one, at the series' stresses, from the states the six-stress
# series' transition settled (joint.smk defines SERIES, SERIES_RUNS and SERIES_DIR, and its
# summary reads these runs). Included after joint.smk.

rule joint_series_inject:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        # the main series' settled states: the transition is the same (docs/joint_shear.md)
        state=f"{JOINT_DIR}/inject/{{jstress}}/settled.bin",
        reference=f"{JOINT_DIR}/inject/{{jstress}}/settled_reference.bin",
        speeds=joint_speeds_input,
    output:
        traces=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/traces.bin",
        reference=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/reference.bin",
        snapshots=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/snapshots.json",
        summary=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/summary.json",
        params=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/params.json",
        run=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/run.json",
    log:
        f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/log",
    params:
        static=lambda w: study_params.joint_inject_static(config, w.jstress,
                                                          series_frequency(w.sfreq)),
        fallback_speeds=[JOINT["c_p_m_s"], JOINT["c_s_m_s"]],
    threads: 2
    resources:
        mem_mb=2000,
        runtime=30,
    run:
        c_p, c_s, source = joint_speeds(list(input.speeds))
        p = study_params.joint_inject_params(params.static, c_p, c_s)
        stage_runner.run_stage(
            stage="joint_series_inject", case=f"{JOINT_CASE}/{wildcards.jstress}/{wildcards.sfreq}",
            executable=input.exe, params=p, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.summary, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--reference-state", input.reference,
                  "--traces", output.traces, "--reference-traces", output.reference,
                  "--snapshots", output.snapshots, "--summary", output.summary,
                  "--from-settled"])


rule joint_series_extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/traces.bin",
        reference=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/reference.bin",
        summary=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/summary.json",
        inject_params=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/params.json",
    output:
        waves=f"{SERIES_DIR}/waves/{{jstress}}/{{sfreq}}/waves.json",
        params=f"{SERIES_DIR}/waves/{{jstress}}/{{sfreq}}/params.json",
        run=f"{SERIES_DIR}/waves/{{jstress}}/{{sfreq}}/run.json",
    log:
        f"{SERIES_DIR}/waves/{{jstress}}/{{sfreq}}/log",
    params:
        static=lambda w: study_params.joint_extract_static(config, series_frequency(w.sfreq)),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        summary, ip = json.load(open(input.summary)), json.load(open(input.inject_params))
        p = study_params.joint_extract_params(params.static, summary["joint_height_m"],
                                              ip["absorb_cp_m_s"])
        stage_runner.run_stage(
            stage="joint_series_waves", case=f"{JOINT_CASE}/{wildcards.jstress}/{wildcards.sfreq}",
            executable=input.exe, params=p, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.waves, repo_dir=REPO, threads=threads,
            args=["--traces", input.traces, "--reference", input.reference,
                  "--out", output.waves])


rule joint_series_fit:
    input:
        exe=os.path.join(BIN, "fit-ddt"),
        waves=f"{SERIES_DIR}/waves/{{jstress}}/{{sfreq}}/waves.json",
        summary=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/summary.json",
        inject_params=f"{SERIES_DIR}/inject/{{jstress}}/{{sfreq}}/params.json",
    output:
        ddt=f"{SERIES_DIR}/ddt/{{jstress}}/{{sfreq}}/ddt.json",
        params=f"{SERIES_DIR}/ddt/{{jstress}}/{{sfreq}}/params.json",
        run=f"{SERIES_DIR}/ddt/{{jstress}}/{{sfreq}}/run.json",
    log:
        f"{SERIES_DIR}/ddt/{{jstress}}/{{sfreq}}/log",
    params:
        band_fraction=JOINT["band_fraction"],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        summary, ip = json.load(open(input.summary)), json.load(open(input.inject_params))
        p = {"rho_kg_m3": summary["rho_continuum_kg_m3"], "c_p_m_s": ip["absorb_cp_m_s"],
             "band_fraction": params.band_fraction}
        stage_runner.run_stage(
            stage="joint_series_ddt", case=f"{JOINT_CASE}/{wildcards.jstress}/{wildcards.sfreq}",
            executable=input.exe, params=p, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.ddt, repo_dir=REPO, threads=threads,
            args=["--waves", input.waves, "--out", output.ddt])
