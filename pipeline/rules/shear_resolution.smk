# The resolution study in shear (docs/joint_shear.md#s-waves-in-the-resolution-study): in every
# packing with shear springs (SHEAR_CASES, resolution.smk), an S wave at each study frequency
# on the same state as the P runs: the bottom platen driven along x, the sides held in y, the
# top's shear dashpot at the packing's c_s (the lattice's long-wave value, or the BPM's
# calibration estimate); extract-waves mode speed on vx; per packing c_s, its dispersion and
# lambda/d at the loss threshold (pipeline/shear_resolution.py), into Table 1 and the table
# resolution_shear. Included after resolution.smk and before database.smk.
import time

import shear_resolution


rule inject_s:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{RESULTS}/packing/{{case}}/state.bin",
        report=lambda w: speeds_file(w.case),
    output:
        traces=f"{RESULTS}/inject_s/{{case}}/{{freq}}/traces.bin",
        summary=f"{RESULTS}/inject_s/{{case}}/{{freq}}/summary.json",
        params=f"{RESULTS}/inject_s/{{case}}/{{freq}}/params.json",
        run=f"{RESULTS}/inject_s/{{case}}/{{freq}}/run.json",
    log:
        f"{RESULTS}/inject_s/{{case}}/{{freq}}/log",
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
            stage="inject_s", case=f"{wildcards.case}/{wildcards.freq}", executable=input.exe,
            params=study_params.inject_params(params.static, report, polarization="S"),
            params_path=output.params, run_path=output.run, log_path=log[0],
            metrics_json=output.summary, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--traces", output.traces,
                  "--summary", output.summary])


rule extract_s:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{RESULTS}/inject_s/{{case}}/{{freq}}/traces.bin",
    output:
        waves=f"{RESULTS}/waves_s/{{case}}/{{freq}}/waves.json",
        params=f"{RESULTS}/waves_s/{{case}}/{{freq}}/params.json",
        run=f"{RESULTS}/waves_s/{{case}}/{{freq}}/run.json",
    log:
        f"{RESULTS}/waves_s/{{case}}/{{freq}}/log",
    params:
        resolved=lambda w: study_params.extract_params(config),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        stage_runner.run_stage(
            stage="waves_s", case=f"{wildcards.case}/{wildcards.freq}", executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.waves, repo_dir=REPO, threads=threads,
            args=["--traces", input.traces, "--out", output.waves])


rule resolution_s:
    input:
        report=f"{RESULTS}/packing/{{case}}/report.json",
        inject=expand(f"{RESULTS}/inject_s/{{{{case}}}}/{{freq}}/params.json", freq=FREQS),
        waves=expand(f"{RESULTS}/waves_s/{{{{case}}}}/{{freq}}/waves.json", freq=FREQS),
        script=os.path.join(REPO, "pipeline/shear_resolution.py"),
    output:
        summary=f"{RESULTS}/resolution_s/{{case}}/summary.json",
        run=f"{RESULTS}/resolution_s/{{case}}/run.json",
    wildcard_constraints:
        case="|".join(re.escape(c) for c in SHEAR_CASES) or "NONE",
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        start = time.monotonic()
        load = lambda path: json.load(open(path))
        threshold = config["resolution"]["loss_threshold"]
        s = shear_resolution.summarise_shear(
            wildcards.case, load(input.report), [load(p) for p in input.inject],
            [load(p) for p in input.waves], threshold)
        stage_runner.write_json_atomic(output.summary, s)
        params = {"case": wildcards.case, "loss_threshold": threshold,
                  "frequencies_Hz": list(config["waves"]["frequencies_Hz"])}
        stage_runner.write_json_atomic(output.run, {
            "stage": "resolution_s", "case": wildcards.case, "params": params,
            "param_hash": stage_runner.param_hash(params), "git_rev": stage_runner.git_rev(REPO),
            "wall_time_s": time.monotonic() - start, "status": "ok", "metrics": s["metrics"]})
