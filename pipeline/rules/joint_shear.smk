# S waves across the compressed joint (docs/joint_shear.md): at every wave stress, from the states
# the P series' transition settled,
#   joint_shear_inject   dynamic-inject mode joint with polarization S: the Ricker on the bottom
#                        platen's vx, sides held in y and loaded by their x reactions, the
#                        top's shear dashpot; the jointed and the intact state;
#   joint_shear_speed    c_s of the intact run, by cross-correlation between its reflected and
#                        transmitted sections (extract-waves mode speed, on vx): the rock's own
#                        S speed at that stress, which times the windows and gives Z_s = rho c_s;
#   joint_shear_extract  extract-waves mode joint (vx, from the traces' polarization);
#   joint_shear_fit      fit-ddt with c_s: K_s from T and from R, corrected for path loss;
#   joint_shear_summary  K_s beside K_n and the static K_s,inc (compress's shear probe), into
#                        the results DB (stage "joint_shear_summary").
# Included after joint.smk (JOINT_*, joint_speeds) and before database.smk.
import joint_params
import joint_shear_summary

SHEAR_ON = JOINT_ON and JOINT.get("shear_waves", {}).get("enabled", True)
SHEAR_DIR = f"{JOINT_DIR}/shear"
SHEAR_FIGS = ["fig02b_ddt_p_and_s", "fig22_shear_stiffness"]


def joint_shear_run_files(wildcards=None):
    if not SHEAR_ON:
        return []
    runs = [f"{SHEAR_DIR}/summary/run.json"]
    for stage in ("inject", "speed", "waves", "ddt"):
        runs += expand(f"{SHEAR_DIR}/{stage}/{{jstress}}/run.json", jstress=JOINT_STRESS)
    return runs


def joint_shear_outputs():
    return [f"{RESULTS}/figures/{name}.png" for name in SHEAR_FIGS] if SHEAR_ON else []


def measured_c_s(path):
    with open(path) as handle:
        return joint_params.measured_shear_speed(json.load(handle), path)


rule joint_shear_inject:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        # the main series' settled states: the transition is the same (docs/joint_shear.md)
        state=f"{JOINT_DIR}/inject/{{jstress}}/settled.bin",
        reference=f"{JOINT_DIR}/inject/{{jstress}}/settled_reference.bin",
        speeds=joint_speeds_input,
    output:
        traces=f"{SHEAR_DIR}/inject/{{jstress}}/traces.bin",
        reference=f"{SHEAR_DIR}/inject/{{jstress}}/reference.bin",
        snapshots=f"{SHEAR_DIR}/inject/{{jstress}}/snapshots.json",
        summary=f"{SHEAR_DIR}/inject/{{jstress}}/summary.json",
        params=f"{SHEAR_DIR}/inject/{{jstress}}/params.json",
        run=f"{SHEAR_DIR}/inject/{{jstress}}/run.json",
    log:
        f"{SHEAR_DIR}/inject/{{jstress}}/log",
    params:
        static=lambda w: study_params.joint_inject_static(config, w.jstress, polarization="S"),
        fallback_speeds=[JOINT["c_p_m_s"], JOINT["c_s_m_s"]],
    threads: 2
    resources:
        mem_mb=2000,
        runtime=30,
    run:
        c_p, c_s, source = joint_speeds(list(input.speeds))
        p = study_params.joint_inject_params(params.static, c_p, c_s)
        stage_runner.run_stage(
            stage="joint_shear_inject", case=f"{JOINT_CASE}/{wildcards.jstress}",
            executable=input.exe, params=p, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.summary, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--reference-state", input.reference,
                  "--traces", output.traces, "--reference-traces", output.reference,
                  "--snapshots", output.snapshots, "--summary", output.summary,
                  "--from-settled"])


rule joint_shear_speed:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        reference=f"{SHEAR_DIR}/inject/{{jstress}}/reference.bin",
    output:
        speed=f"{SHEAR_DIR}/speed/{{jstress}}/speed.json",
        params=f"{SHEAR_DIR}/speed/{{jstress}}/params.json",
        run=f"{SHEAR_DIR}/speed/{{jstress}}/run.json",
    log:
        f"{SHEAR_DIR}/speed/{{jstress}}/log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        # sections 1 and 2 (reflected and transmitted heights, 273 mm apart in the paper
        # study): inside the rock, away from the driven platen
        p = {"mode": "speed", "speed_sections": [1, 2], "reference_section": 1}
        stage_runner.run_stage(
            stage="joint_shear_speed", case=f"{JOINT_CASE}/{wildcards.jstress}",
            executable=input.exe, params=p, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.speed, repo_dir=REPO, threads=threads,
            args=["--traces", input.reference, "--out", output.speed])


rule joint_shear_extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{SHEAR_DIR}/inject/{{jstress}}/traces.bin",
        reference=f"{SHEAR_DIR}/inject/{{jstress}}/reference.bin",
        summary=f"{SHEAR_DIR}/inject/{{jstress}}/summary.json",
        speed=f"{SHEAR_DIR}/speed/{{jstress}}/speed.json",
    output:
        waves=f"{SHEAR_DIR}/waves/{{jstress}}/waves.json",
        params=f"{SHEAR_DIR}/waves/{{jstress}}/params.json",
        run=f"{SHEAR_DIR}/waves/{{jstress}}/run.json",
    log:
        f"{SHEAR_DIR}/waves/{{jstress}}/log",
    params:
        static=lambda w: study_params.joint_extract_static(config),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        summary = json.load(open(input.summary))
        p = study_params.joint_shear_extract_params(params.static, summary["joint_height_m"],
                                                    measured_c_s(input.speed))
        stage_runner.run_stage(
            stage="joint_shear_waves", case=f"{JOINT_CASE}/{wildcards.jstress}",
            executable=input.exe, params=p, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.waves, repo_dir=REPO, threads=threads,
            args=["--traces", input.traces, "--reference", input.reference,
                  "--out", output.waves])


rule joint_shear_fit:
    input:
        exe=os.path.join(BIN, "fit-ddt"),
        waves=f"{SHEAR_DIR}/waves/{{jstress}}/waves.json",
        summary=f"{SHEAR_DIR}/inject/{{jstress}}/summary.json",
        speed=f"{SHEAR_DIR}/speed/{{jstress}}/speed.json",
    output:
        ddt=f"{SHEAR_DIR}/ddt/{{jstress}}/ddt.json",
        params=f"{SHEAR_DIR}/ddt/{{jstress}}/params.json",
        run=f"{SHEAR_DIR}/ddt/{{jstress}}/run.json",
    log:
        f"{SHEAR_DIR}/ddt/{{jstress}}/log",
    params:
        band_fraction=JOINT["band_fraction"],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        summary = json.load(open(input.summary))
        p = {"rho_kg_m3": summary["rho_continuum_kg_m3"], "c_s_m_s": measured_c_s(input.speed),
             "band_fraction": params.band_fraction}
        stage_runner.run_stage(
            stage="joint_shear_ddt", case=f"{JOINT_CASE}/{wildcards.jstress}",
            executable=input.exe, params=p, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.ddt, repo_dir=REPO, threads=threads,
            args=["--waves", input.waves, "--out", output.ddt])


rule joint_shear_summary:
    input:
        compress=f"{JOINT_DIR}/compress/result.json",
        normal=f"{JOINT_DIR}/summary/summary.json",
        ddt=expand(f"{SHEAR_DIR}/ddt/{{jstress}}/ddt.json", jstress=JOINT_STRESS),
        speed=expand(f"{SHEAR_DIR}/speed/{{jstress}}/speed.json", jstress=JOINT_STRESS),
        inject=expand(f"{SHEAR_DIR}/inject/{{jstress}}/summary.json", jstress=JOINT_STRESS),
        speeds=joint_speeds_input,
        script=os.path.join(REPO, "pipeline/joint_shear_summary.py"),
    output:
        summary=f"{SHEAR_DIR}/summary/summary.json",
        run=f"{SHEAR_DIR}/summary/run.json",
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        start = time.monotonic()
        load = lambda path: json.load(open(path))
        s = joint_shear_summary.shear_summary(
            JOINT["stresses_Pa"], load(input.compress), load(input.normal),
            [load(p) for p in input.ddt], [load(p) for p in input.speed],
            [load(p) for p in input.inject], c_p=joint_speeds(list(input.speeds))[0])
        stage_runner.write_json_atomic(output.summary, s)
        params = {"stresses_Pa": list(JOINT["stresses_Pa"])}
        stage_runner.write_json_atomic(output.run, {
            "stage": "joint_shear_summary", "case": JOINT_CASE, "params": params,
            "param_hash": stage_runner.param_hash(params), "git_rev": stage_runner.git_rev(REPO),
            "wall_time_s": time.monotonic() - start, "status": "ok", "metrics": s["metrics"]})


rule figure_joint_shear:
    input:
        script=os.path.join(REPO, "pipeline/figures/{shfig}.py"),
        summary=f"{SHEAR_DIR}/summary/summary.json",
    output:
        report(f"{RESULTS}/figures/{{shfig}}.png", caption="../report/figure.rst",
               category="Joint: shear waves"),
    wildcard_constraints:
        shfig="|".join(SHEAR_FIGS),
    log:
        f"{RESULTS}/figures/{{shfig}}.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --joint-dir ' + JOINT_DIR + ' --summary {input.summary} --out {output} 2> {log}'
