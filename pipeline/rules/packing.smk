# Stage 1: build each organised packing and report its continuum properties.

rule packing:
    input:
        exe=os.path.join(BIN, "packing"),
    output:
        state=f"{RESULTS}/packing/{{case}}/state.bin",
        report=f"{RESULTS}/packing/{{case}}/report.json",
        params=f"{RESULTS}/packing/{{case}}/params.json",
        run=f"{RESULTS}/packing/{{case}}/run.json",
    log:
        f"{RESULTS}/packing/{{case}}/log",
    params:
        # A change to any value here re-runs this job (and, through its outputs, every later one).
        resolved=lambda w: study_params.packing_params(config, w.case),
    threads: 1
    resources:
        # a bpm packing runs the genesis (the paper's took 41 s); a lattice is built in under a second
        mem_mb=lambda w: 4000 if study_params.is_bpm(config, w.case) else 1000,
        runtime=lambda w: 60 if study_params.is_bpm(config, w.case) else 10,
    run:
        stage_runner.run_stage(
            stage="packing", case=wildcards.case, executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.report, repo_dir=REPO, threads=threads,
            args=["--out", output.state, "--report", output.report])
