# How much the resolution study's c_p depends on how the travel time is measured: six
# estimators (pipeline/speed_estimators.py, docs/speed_estimators.md) on the kept traces of
# every packing and frequency, and of the BPM's calibration run; a table and a figure.
# Included after resolution.smk (BPM_CASES) and before database.smk, which ingests
# speed_estimator_run_files().


def speed_estimator_run_files():
    runs = expand(f"{RESULTS}/speed_estimators/{{case}}/{{freq}}/run.json", case=CASES,
                  freq=FREQS)
    return runs + expand(f"{RESULTS}/speed_estimators/{{case}}/calibration/run.json",
                         case=BPM_CASES)


def speed_estimator_outputs():
    return [f"{RESULTS}/tables/{stem}.{ext}"
            for stem in ("speed_estimators", "speed_estimators_summary")
            for ext in ("md", "csv", "json")] + [f"{RESULTS}/figures/speed_estimators.png"]


def estimate_speeds(stage_input, output, log_path, case, params):
    stage_runner.run_stage(
        stage="speed_estimators", case=case, executable=stage_input.tool, params=params,
        params_path=output.params, run_path=output.run, log_path=log_path,
        metrics_json=output.estimates, repo_dir=REPO,
        args=["--traces", stage_input.traces, "--waves", stage_input.waves,
              "--out", output.estimates])


rule speed_estimators:
    input:
        tool=os.path.join(REPO, "pipeline/speed_estimators.py"),
        reader=os.path.join(REPO, "pipeline/bpm_traces.py"),
        traces=f"{RESULTS}/inject/{{case}}/{{freq}}/traces.bin",
        waves=f"{RESULTS}/waves/{{case}}/{{freq}}/waves.json",
    output:
        estimates=f"{RESULTS}/speed_estimators/{{case}}/{{freq}}/estimates.json",
        params=f"{RESULTS}/speed_estimators/{{case}}/{{freq}}/params.json",
        run=f"{RESULTS}/speed_estimators/{{case}}/{{freq}}/run.json",
    log:
        f"{RESULTS}/speed_estimators/{{case}}/{{freq}}/log",
    params:
        resolved=lambda w: study_params.speed_estimator_params(config),
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        estimate_speeds(input, output, log[0], f"{wildcards.case}/{wildcards.freq}",
                        params.resolved)

rule speed_estimators_calibration:
    input:
        tool=os.path.join(REPO, "pipeline/speed_estimators.py"),
        reader=os.path.join(REPO, "pipeline/bpm_traces.py"),
        traces=f"{RESULTS}/calibration/{{case}}/inject/traces.bin",
        waves=f"{RESULTS}/calibration/{{case}}/waves/waves.json",
    output:
        estimates=f"{RESULTS}/speed_estimators/{{case}}/calibration/estimates.json",
        params=f"{RESULTS}/speed_estimators/{{case}}/calibration/params.json",
        run=f"{RESULTS}/speed_estimators/{{case}}/calibration/run.json",
    log:
        f"{RESULTS}/speed_estimators/{{case}}/calibration/log",
    params:
        resolved=lambda w: study_params.speed_estimator_params(config),
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        estimate_speeds(input, output, log[0], f"{wildcards.case}/calibration", params.resolved)

rule speed_estimator_tables:
    input:
        tool=os.path.join(REPO, "pipeline/speed_estimator_tables.py"),
        paper=os.path.join(REPO, "pipeline/resolution_tables.py"),  # the paper's values
        estimates=[f.replace("run.json", "estimates.json") for f in speed_estimator_run_files()],
        reports=expand(f"{RESULTS}/packing/{{case}}/report.json", case=CASES),
        packings=expand(f"{RESULTS}/packing/{{case}}/params.json", case=CASES),
    output:
        [report(t, caption="../report/tables.rst", category="Tables") if t.endswith(".csv")
         else t for t in speed_estimator_outputs() if "/tables/" in t],
    log:
        f"{RESULTS}/tables/speed_estimators.log",
    params:
        results=RESULTS,
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.tool} --results {params.results} --out-dir {params.results}/tables 2> {log}'

rule figure_speed_estimators:
    input:
        script=os.path.join(REPO, "pipeline/figures/speed_estimators.py"),
        tables=[t for t in speed_estimator_outputs() if t.endswith(".json")],
    output:
        report(f"{RESULTS}/figures/speed_estimators.png", caption="../report/figure.rst",
               category="Wave speed and resolution"),
    log:
        f"{RESULTS}/figures/speed_estimators.log",
    params:
        tables=f"{RESULTS}/tables",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --tables {params.tables} --out {output} 2> {log}'
