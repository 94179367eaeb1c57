# The resolution study (Resende et al. 2010, Sect. 2.10-2.13): how many particles per
# wavelength each packing needs. The waves themselves are the inject/extract jobs of waves.smk
# (one per packing and frequency); this file adds
#   - the BPM's calibration pass: the absorbing top needs the packing's own c_p, which an
#     unorganised packing only has once measured. One inject + extract at
#     resolution.calibration_frequency_Hz absorbs with the config's first guess
#     (c_p_guess_m_s, c_s_guess_m_s); its measured mid-model c_p then absorbs in every study
#     run of that packing (`speeds.json`, the inject rule's `report` input). The lattices'
#     first pass is their analytic speed (packing report);
#   - a per-packing summary (stage "resolution" in the database: c_p_mean, dispersion,
#     lambda_over_d_5pct, ...), the tables and Figs. 11-15.
# Included before database.smk, which ingests resolution_run_files().
import json

import resolution_tables

BPM_CASES = [c for c in CASES if study_params.is_bpm(config, c)]
FIGURE_SCRIPTS = ["fig11_ricker", "fig12_velocity_along_model", "fig13_velocity_change",
                  "fig14_amplitude_decay", "fig15_amplitude_loss"]
# S waves in the packings with shear springs (shear_resolution.smk), in Table 1 and a table
SHEAR_CASES = ([c for c in CASES if config["packings"][c]["ks_over_kn"] > 0]
               if config["resolution"].get("shear_waves", True) else [])
TABLES = [f"{RESULTS}/tables/{stem}.{ext}"
          for stem in ("table1_packings", "resolution") + (("resolution_shear",) * bool(SHEAR_CASES))
          for ext in ("md", "csv", "json")]


def speeds_file(case):
    """Where a packing's study runs take their absorbing speeds from."""
    if study_params.is_bpm(config, case):
        return f"{RESULTS}/calibration/{case}/speeds.json"
    return f"{RESULTS}/packing/{case}/report.json"


def resolution_run_files():
    runs = expand(f"{RESULTS}/resolution/{{case}}/run.json", case=CASES)
    runs += expand(f"{RESULTS}/resolution_s/{{case}}/run.json", case=SHEAR_CASES)
    for stage in ("inject_s", "waves_s"):
        runs += expand(f"{RESULTS}/{stage}/{{case}}/{{freq}}/run.json", case=SHEAR_CASES,
                       freq=FREQS)
    for stage in ("inject", "waves"):
        runs += expand(f"{RESULTS}/calibration/{{case}}/{stage}/run.json", case=BPM_CASES)
    return runs


def resolution_outputs():
    return TABLES + [f"{RESULTS}/figures/{name}.png" for name in FIGURE_SCRIPTS]


def summary_params(case):
    pack = config["packings"][case]
    paper = resolution_tables.PAPER.get(
        resolution_tables.paper_key(pack["kind"], pack["ks_over_kn"]), {})
    return {
        "case": case,
        "kind": pack["kind"],
        "frequencies_Hz": list(config["waves"]["frequencies_Hz"]),
        "speed_sections": list(config["waves"]["speed_sections"]),
        "reference_section": config["waves"]["reference_section"],
        "loss_threshold": config["resolution"]["loss_threshold"],
        "c_p_paper_m_s": paper.get("c_p_m_s"),
        "lambda_over_d_paper": paper.get("lambda_over_d_5pct"),
    }


rule calibration_inject:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{RESULTS}/packing/{{case}}/state.bin",
    output:
        traces=f"{RESULTS}/calibration/{{case}}/inject/traces.bin",
        summary=f"{RESULTS}/calibration/{{case}}/inject/summary.json",
        params=f"{RESULTS}/calibration/{{case}}/inject/params.json",
        run=f"{RESULTS}/calibration/{{case}}/inject/run.json",
    log:
        f"{RESULTS}/calibration/{{case}}/inject/log",
    params:
        static=lambda w: study_params.calibration_static_params(config, w.case),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    run:
        static, guess = params.static
        stage_runner.run_stage(
            stage="calibration_inject", case=wildcards.case, executable=input.exe,
            params=study_params.inject_params(static, guess),
            params_path=output.params, run_path=output.run, log_path=log[0],
            metrics_json=output.summary, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--traces", output.traces,
                  "--summary", output.summary])

rule calibration_extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{RESULTS}/calibration/{{case}}/inject/traces.bin",
    output:
        waves=f"{RESULTS}/calibration/{{case}}/waves/waves.json",
        params=f"{RESULTS}/calibration/{{case}}/waves/params.json",
        run=f"{RESULTS}/calibration/{{case}}/waves/run.json",
    log:
        f"{RESULTS}/calibration/{{case}}/waves/log",
    params:
        resolved=lambda w: study_params.extract_params(config),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        stage_runner.run_stage(
            stage="calibration_waves", case=wildcards.case, executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.waves, repo_dir=REPO, threads=threads,
            args=["--traces", input.traces, "--out", output.waves])

rule calibration_speeds:
    input:
        waves=f"{RESULTS}/calibration/{{case}}/waves/waves.json",
    output:
        f"{RESULTS}/calibration/{{case}}/speeds.json",
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        with open(input.waves) as handle:
            waves = json.load(handle)
        stage_runner.write_json_atomic(
            output[0], study_params.calibration_speeds(config, wildcards.case, waves))

rule resolution_summary:
    input:
        tool=os.path.join(REPO, "pipeline/resolution_tables.py"),
        analysis=os.path.join(REPO, "pipeline/resolution_summary.py"),
        report=f"{RESULTS}/packing/{{case}}/report.json",
        inject=expand(f"{RESULTS}/inject/{{{{case}}}}/{{freq}}/params.json", freq=FREQS),
        waves=expand(f"{RESULTS}/waves/{{{{case}}}}/{{freq}}/waves.json", freq=FREQS),
    output:
        summary=f"{RESULTS}/resolution/{{case}}/summary.json",
        params=f"{RESULTS}/resolution/{{case}}/params.json",
        run=f"{RESULTS}/resolution/{{case}}/run.json",
    log:
        f"{RESULTS}/resolution/{{case}}/log",
    params:
        resolved=lambda w: summary_params(w.case),
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        stage_runner.run_stage(
            stage="resolution", case=wildcards.case, executable=input.tool,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.summary, repo_dir=REPO,
            args=["summary", "--report", input.report, "--inject", *input.inject,
                  "--waves", *input.waves, "--out", output.summary])

rule resolution_tables:
    input:
        tool=os.path.join(REPO, "pipeline/resolution_tables.py"),
        reports=expand(f"{RESULTS}/packing/{{case}}/report.json", case=CASES),
        summaries=expand(f"{RESULTS}/resolution/{{case}}/summary.json", case=CASES),
        shear=expand(f"{RESULTS}/resolution_s/{{case}}/summary.json", case=SHEAR_CASES),
    output:
        # the CSV tables in the Snakemake report; the .md and .json beside them are the same
        [report(t, caption="../report/tables.rst", category="Tables") if t.endswith(".csv")
         else t for t in TABLES],
    log:
        f"{RESULTS}/tables/log",
    params:
        results=RESULTS,
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.tool} tables --results {params.results} --out-dir {params.results}/tables 2> {log}'

# Figures 11-15: each script reads only results/<name>/ and writes one figure.
rule resolution_figure:
    input:
        script=os.path.join(REPO, "pipeline/figures/{figure}.py"),
        summaries=expand(f"{RESULTS}/resolution/{{case}}/summary.json", case=CASES),
        reports=expand(f"{RESULTS}/packing/{{case}}/report.json", case=CASES),
    output:
        report(f"{RESULTS}/figures/{{figure}}.png", caption="../report/figure.rst",
               category="Wave speed and resolution"),
    log:
        f"{RESULTS}/figures/{{figure}}.log",
    params:
        results=RESULTS,
        frequency=config["resolution"]["figure_frequency_Hz"],
    wildcard_constraints:
        figure="|".join(FIGURE_SCRIPTS),
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --results {params.results} --frequency {params.frequency} '
        '--out {output} 2> {log}'
