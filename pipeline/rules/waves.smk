# Stage 2: inject a Ricker wavelet at the bottom strip and record the probe sections.
# Stage 3: extract arrival times, amplitudes and wave speeds from the traces.
# Two jobs, so that changing only the extraction settings does not re-run the injection.
import json

rule inject:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{RESULTS}/packing/{{case}}/state.bin",
        # absorbing speeds: the lattice's packing report (analytic c_p), or the BPM's
        # calibration run (speeds_file, resolution.smk)
        report=lambda w: speeds_file(w.case),
    output:
        traces=f"{RESULTS}/inject/{{case}}/{{freq}}/traces.bin",
        summary=f"{RESULTS}/inject/{{case}}/{{freq}}/summary.json",
        params=f"{RESULTS}/inject/{{case}}/{{freq}}/params.json",
        run=f"{RESULTS}/inject/{{case}}/{{freq}}/run.json",
    log:
        f"{RESULTS}/inject/{{case}}/{{freq}}/log",
    params:
        static=lambda w: study_params.inject_static_params(
            config, w.case, study_params.frequency_from_label(config, w.freq)),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    run:
        with open(input.report) as handle:
            report = json.load(handle)
        stage_runner.run_stage(
            stage="inject", case=f"{wildcards.case}/{wildcards.freq}", executable=input.exe,
            params=study_params.inject_params(params.static, report),
            params_path=output.params, run_path=output.run, log_path=log[0],
            metrics_json=output.summary, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--traces", output.traces,
                  "--summary", output.summary])

rule extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{RESULTS}/inject/{{case}}/{{freq}}/traces.bin",
    output:
        waves=f"{RESULTS}/waves/{{case}}/{{freq}}/waves.json",
        params=f"{RESULTS}/waves/{{case}}/{{freq}}/params.json",
        run=f"{RESULTS}/waves/{{case}}/{{freq}}/run.json",
    log:
        f"{RESULTS}/waves/{{case}}/{{freq}}/log",
    params:
        resolved=lambda w: study_params.extract_params(config),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        stage_runner.run_stage(
            stage="waves", case=f"{wildcards.case}/{wildcards.freq}", executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.waves, repo_dir=REPO, threads=threads,
            args=["--traces", input.traces, "--out", output.waves])
