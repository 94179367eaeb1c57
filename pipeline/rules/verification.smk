# Verification (issues 2, 6 and 7; pipeline/verification_params.py): the absorbing top's
# reflection and the DDT fit on linear interfaces of known K, run by the study's executables
# so that their numbers are in the results database and the report.
#   verify_packing   packing: the narrow rectangular columns (one per case);
#   verify_inject    dynamic-inject: the Ricker P pulse through each column;
#   verify_absorbing extract-waves mode reflection: short column against the tall one;
#   verify_extract   extract-waves mode joint: each interface against the column without one;
#   verify_fit       fit-ddt: K_T, K_R and the energy balance of each interface;
#   verify_summary   the table of the report (stage "verification").
# Included before database.smk, which ingests verification_run_files().
import json
import time

import verification_params

VERIFY = config["verification"]
VERIFY_ON = VERIFY["enabled"] and "rectangular" in config["packings"]
VERIFY_DIR = f"{RESULTS}/verification"
VERIFY_CASES = verification_params.cases(config)
VERIFY_K = [verification_params.stiffness_label(s) for s in VERIFY["stiffness_over_omega_Z"]]

wildcard_constraints:
    vcase="|".join(re.escape(c) for c in VERIFY_CASES),
    vk="|".join(re.escape(k) for k in VERIFY_K) or "NONE",


def verification_outputs():
    return [f"{VERIFY_DIR}/summary/summary.json"] if VERIFY_ON else []


def verification_run_files(wildcards=None):
    if not VERIFY_ON:
        return []
    runs = expand(f"{VERIFY_DIR}/packing/{{c}}/run.json", c=VERIFY_CASES)
    runs += expand(f"{VERIFY_DIR}/inject/{{c}}/run.json", c=VERIFY_CASES)
    runs += expand(f"{VERIFY_DIR}/{{s}}/{{k}}/run.json", s=("extract", "ddt"), k=VERIFY_K)
    return runs + [f"{VERIFY_DIR}/absorbing/run.json", f"{VERIFY_DIR}/summary/run.json"]


def _verify_stage(stage, case, exe, params, output, log, threads, args, result):
    stage_runner.run_stage(
        stage=stage, case=case, executable=exe, params=params, params_path=output.params,
        run_path=output.run, log_path=log[0], metrics_json=result, repo_dir=REPO,
        threads=threads, args=args)


rule verify_packing:
    input:
        exe=os.path.join(BIN, "packing"),
    output:
        state=f"{VERIFY_DIR}/packing/{{vcase}}/state.bin",
        report=f"{VERIFY_DIR}/packing/{{vcase}}/report.json",
        params=f"{VERIFY_DIR}/packing/{{vcase}}/params.json",
        run=f"{VERIFY_DIR}/packing/{{vcase}}/run.json",
    log:
        f"{VERIFY_DIR}/packing/{{vcase}}/log",
    params:
        resolved=lambda w: verification_params.packing_params(config, w.vcase),
    resources:
        mem_mb=500,
        runtime=5,
    run:
        _verify_stage("verify_packing", wildcards.vcase, input.exe, params.resolved, output, log,
                      threads, ["--out", output.state, "--report", output.report], output.report)


rule verify_inject:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{VERIFY_DIR}/packing/{{vcase}}/state.bin",
    output:
        traces=f"{VERIFY_DIR}/inject/{{vcase}}/traces.bin",
        summary=f"{VERIFY_DIR}/inject/{{vcase}}/summary.json",
        params=f"{VERIFY_DIR}/inject/{{vcase}}/params.json",
        run=f"{VERIFY_DIR}/inject/{{vcase}}/run.json",
    log:
        f"{VERIFY_DIR}/inject/{{vcase}}/log",
    params:
        resolved=lambda w: verification_params.inject_params(config, w.vcase),
    # at 11k balls or fewer one thread is faster than two (test_linear_interface.cpp)
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    run:
        _verify_stage("verify_inject", wildcards.vcase, input.exe, params.resolved, output, log,
                      threads, ["--state", input.state, "--traces", output.traces,
                                "--summary", output.summary], output.summary)


rule verify_absorbing:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        short=f"{VERIFY_DIR}/inject/absorb_short/traces.bin",
        tall=f"{VERIFY_DIR}/inject/absorb_tall/traces.bin",
    output:
        result=f"{VERIFY_DIR}/absorbing/reflection.json",
        params=f"{VERIFY_DIR}/absorbing/params.json",
        run=f"{VERIFY_DIR}/absorbing/run.json",
    log:
        f"{VERIFY_DIR}/absorbing/log",
    params:
        resolved=lambda w: verification_params.reflection_params(),
    resources:
        mem_mb=500,
        runtime=5,
    run:
        _verify_stage("verify_absorbing", "absorb", input.exe,
                      params.resolved, output, log, threads,
                      ["--traces", input.short, "--reference", input.tall,
                       "--out", output.result], output.result)


rule verify_extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{VERIFY_DIR}/inject/interface_{{vk}}/traces.bin",
        reference=f"{VERIFY_DIR}/inject/interface_none/traces.bin",
    output:
        waves=f"{VERIFY_DIR}/extract/{{vk}}/waves.json",
        params=f"{VERIFY_DIR}/extract/{{vk}}/params.json",
        run=f"{VERIFY_DIR}/extract/{{vk}}/run.json",
    log:
        f"{VERIFY_DIR}/extract/{{vk}}/log",
    params:
        resolved=lambda w: verification_params.extract_params(config),
    resources:
        mem_mb=500,
        runtime=5,
    run:
        _verify_stage("verify_extract", wildcards.vk, input.exe,
                      params.resolved, output, log, threads,
                      ["--traces", input.traces, "--reference", input.reference,
                       "--out", output.waves], output.waves)


rule verify_fit:
    input:
        exe=os.path.join(BIN, "fit-ddt"),
        waves=f"{VERIFY_DIR}/extract/{{vk}}/waves.json",
    output:
        ddt=f"{VERIFY_DIR}/ddt/{{vk}}/ddt.json",
        params=f"{VERIFY_DIR}/ddt/{{vk}}/params.json",
        run=f"{VERIFY_DIR}/ddt/{{vk}}/run.json",
    log:
        f"{VERIFY_DIR}/ddt/{{vk}}/log",
    params:
        resolved=lambda w: verification_params.fit_params(config),
    resources:
        mem_mb=500,
        runtime=5,
    run:
        _verify_stage("verify_fit", wildcards.vk, input.exe,
                      params.resolved, output, log, threads,
                      ["--waves", input.waves, "--out", output.ddt], output.ddt)


rule verify_summary:
    input:
        reflection=f"{VERIFY_DIR}/absorbing/reflection.json",
        ddt=expand(f"{VERIFY_DIR}/ddt/{{vk}}/ddt.json", vk=VERIFY_K),
    output:
        summary=f"{VERIFY_DIR}/summary/summary.json",
        run=f"{VERIFY_DIR}/summary/run.json",
    resources:
        mem_mb=500,
        runtime=5,
    run:
        start = time.monotonic()
        load = lambda path: json.load(open(path))
        s = verification_params.summary(config, load(input.reflection),
                                        [load(p) for p in input.ddt])
        stage_runner.write_json_atomic(output.summary, s)
        params = {"stiffness_over_omega_Z": list(VERIFY["stiffness_over_omega_Z"])}
        stage_runner.write_json_atomic(output.run, {
            "stage": "verification", "case": "summary", "params": params,
            "param_hash": stage_runner.param_hash(params), "git_rev": stage_runner.git_rev(REPO),
            "wall_time_s": time.monotonic() - start, "status": "ok", "metrics": s["metrics"]})
