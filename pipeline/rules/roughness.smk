# The roughness study (docs/roughness_study.md): `snakemake roughness`, not part of `all`.
# Every joint of roughness.{hurst x upper_offsets_m x seeds}, and the paper's flat cut, is cut
# into the joint chain's specimen (joint.smk's joint_packing) and measured the same way:
#   roughness_compress  compress mode joint: the closure curve with its Bandis fit, contacts
#                       against stress and K_inc at the wave stresses; the flat joint's run is
#                       the study's one intact run, which the rough joints read (--intact-from);
#   roughness_inject    per wave stress, the P pulse at joint.frequency_Hz across the joint;
#                       the rough joints record at the flat joint's probe balls and take its
#                       intact record (--probes-from, --reference-traces-from), so one intact
#                       run serves every joint (docs/roughness_study.md#one-intact-run);
#   roughness_extract, roughness_fit   the joint chain's extraction and DDT fit;
#   roughness_joint     one joint's summary: roughness measures, Bandis, K_inc, K_T, K_R, the
#                       contacts and their spacing; one run record per joint in the database;
#   roughness_database, roughness_figure, roughness_report: roughness_report.smk;
#   the frequency series: roughness_series.smk.
# Included after joint.smk (its packing, speeds and parameter helpers).
import roughness_params
import roughness_summary

ROUGH_DIR = f"{RESULTS}/roughness"
# Threads of the study's runs after the flat joint's compression, which every other run waits
# for and keeps two: the study is some 250 independent runs, and two one-thread runs side by
# side step 16 % more balls a second than one run on two threads (the 45,000-ball specimen:
# 2 x 1,250 against 2,150 steps/s in compress, 2 x 1,540 against 2,630 in dynamic-inject). The
# bytes do not depend on the thread count (tests/unit/test_thread_determinism.cpp).
ROUGH_THREADS = 1
ROUGH_JOINTS = roughness_params.joint_labels(config)
ROUGH_ONLY = [j for j in ROUGH_JOINTS if j != roughness_params.FLAT]
# the frequency series' stresses (joint.frequency_series) when roughness.frequency_series is on
ROUGH_SERIES = config["roughness"]["frequency_series"]
ROUGH_SERIES_STRESS = sorted({s for s, _ in SERIES_RUNS}) if ROUGH_SERIES else []
ROUGH_FIGS = ["roughness_bandis_vs_jrc", "roughness_stiffness_vs_spacing",
              "roughness_contacts_vs_stress", "roughness_closure"]

wildcard_constraints:
    rjoint="|".join(re.escape(j) for j in ROUGH_JOINTS),
    rough="|".join(re.escape(j) for j in ROUGH_ONLY) or "NONE",


def roughness_run(stage, exe, params, output, log, threads, case, args):
    stage_runner.run_stage(
        stage=stage, case=case, executable=exe, params=params, params_path=output.params,
        run_path=output.run, log_path=log, metrics_json=output[0], repo_dir=REPO,
        threads=threads, args=args)


def roughness_compress_outputs(joint, intact):
    d = f"{ROUGH_DIR}/compress/{joint}"
    out = {"result": f"{d}/result.json", "params": f"{d}/params.json", "run": f"{d}/run.json",
           "states": [f"{d}/states/{s}MPa.bin" for s in JOINT_STRESS]}
    if intact:
        out["intact"] = f"{d}/intact.json"
        out["intact_states"] = [f"{d}/states/intact/{s}MPa.bin" for s in JOINT_STRESS]
    return out


rule roughness_compress_flat:
    input:
        exe=os.path.join(BIN, "compress"),
        state=f"{JOINT_DIR}/packing/state.bin",
    output:
        **roughness_compress_outputs(roughness_params.FLAT, intact=True),
    log:
        f"{ROUGH_DIR}/compress/flat/log",
    params:
        resolved=lambda w: roughness_params.compress_params(config, roughness_params.FLAT),
    threads: 2
    resources:
        mem_mb=4000,
        runtime=60,
    run:
        roughness_run("roughness_compress", input.exe, params.resolved, output, log[0], threads,
                      "flat", ["--state", input.state, "--out-dir", os.path.dirname(output.result)])


rule roughness_compress:
    input:
        exe=os.path.join(BIN, "compress"),
        state=f"{JOINT_DIR}/packing/state.bin",
        intact=f"{ROUGH_DIR}/compress/flat/intact.json",
    output:
        **roughness_compress_outputs("{rough}", intact=False),
    log:
        f"{ROUGH_DIR}/compress/{{rough}}/log",
    params:
        resolved=lambda w: roughness_params.compress_params(config, w.rough),
    threads: ROUGH_THREADS
    resources:
        mem_mb=4000,
        runtime=60,
    run:
        roughness_run("roughness_compress", input.exe, params.resolved, output, log[0], threads,
                      wildcards.rough,
                      ["--state", input.state, "--out-dir", os.path.dirname(output.result),
                       "--intact-from", os.path.dirname(input.intact)])


def roughness_inject_outputs(joint, settled=False, settled_reference=False):
    """settled: the joint's settled state, kept at the frequency series' stresses; settled
    reference: the intact one, which the flat joint's runs keep for every joint's."""
    d = f"{ROUGH_DIR}/inject/{joint}/{{jstress}}"
    out = {name: f"{d}/{name}.{ext}" for name, ext in
           (("summary", "json"), ("traces", "bin"), ("reference", "bin"), ("snapshots", "json"),
            ("params", "json"), ("run", "json"))}
    if settled:
        out["settled"] = f"{d}/settled.bin"
    if settled_reference:
        out["settled_reference"] = f"{d}/settled_reference.bin"
    return out


def flat_record(run_dir):
    """The flat joint's wave run in run_dir (inject/flat/<stress>[/<freq>]), whose probe balls
    and intact record every rough joint's run of the same stress and pulse shares."""
    return {"flat_traces": f"{run_dir}/traces.bin", "flat_reference": f"{run_dir}/reference.bin"}


def shared_reference_args(input):
    """dynamic-inject's arguments taking the flat joint's probes and intact record."""
    return ["--probes-from", input.flat_traces, "--reference-traces-from", input.flat_reference]


def roughness_inject_run(input, output, params, log, threads, joint, stress, extra,
                         stage="roughness_inject"):
    c_p, c_s, source = joint_speeds(list(input.speeds))
    p = study_params.joint_inject_params(params.static, c_p, c_s)
    roughness_run(stage, input.exe, p, output, log, threads, f"{joint}/{stress}",
                  ["--state", input.state, "--reference-state", input.reference,
                   "--traces", output.traces, "--reference-traces", output.reference,
                   "--snapshots", output.snapshots, "--summary", output.summary, *extra])


# the flat joint's run settles the intact reference and keeps it for the rough joints' runs
rule roughness_inject_flat:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{ROUGH_DIR}/compress/flat/states/{{jstress}}MPa.bin",
        reference=f"{ROUGH_DIR}/compress/flat/states/intact/{{jstress}}MPa.bin",
        speeds=joint_speeds_input,
    output:
        **roughness_inject_outputs(roughness_params.FLAT, settled=True, settled_reference=True),
    log:
        f"{ROUGH_DIR}/inject/flat/{{jstress}}/log",
    params:
        static=lambda w: roughness_params.inject_static(config, w.jstress),
        fallback_speeds=[JOINT["c_p_m_s"], JOINT["c_s_m_s"]],
    threads: ROUGH_THREADS
    resources:
        mem_mb=2000,
        runtime=30,
    run:
        roughness_inject_run(input, output, params, log[0], threads, "flat", wildcards.jstress,
                             ["--settled-reference-state", output.settled_reference,
                              "--settled-state", output.settled])


rule roughness_inject:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{ROUGH_DIR}/compress/{{rough}}/states/{{jstress}}MPa.bin",
        reference=f"{ROUGH_DIR}/inject/flat/{{jstress}}/settled_reference.bin",
        speeds=joint_speeds_input,
        **flat_record(f"{ROUGH_DIR}/inject/flat/{{jstress}}"),
    output:
        **roughness_inject_outputs("{rough}"),
    wildcard_constraints:
        # the series' stresses keep the settled state (roughness_series.smk)
        jstress="|".join(re.escape(s) for s in JOINT_STRESS if s not in ROUGH_SERIES_STRESS)
        or "NONE",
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
                             wildcards.jstress, ["--reference-settled", *shared_reference_args(input)])


def roughness_extract_run(input, output, static, log, threads, stage, case):
    """extract-waves mode joint on one wave run, timed at its measured c_p."""
    summary, ip = json.load(open(input.summary)), json.load(open(input.inject_params))
    p = study_params.joint_extract_params(static, summary["joint_height_m"], ip["absorb_cp_m_s"])
    roughness_run(stage, input.exe, p, output, log, threads, case,
                  ["--traces", input.traces, "--reference", input.reference,
                   "--out", output.waves])


def roughness_fit_run(input, output, band_fraction, log, threads, stage, case):
    """fit-ddt on one wave run's extraction, with its continuum density and c_p."""
    summary, ip = json.load(open(input.summary)), json.load(open(input.inject_params))
    p = {"rho_kg_m3": summary["rho_continuum_kg_m3"], "c_p_m_s": ip["absorb_cp_m_s"],
         "band_fraction": band_fraction}
    roughness_run(stage, input.exe, p, output, log, threads, case,
                  ["--waves", input.waves, "--out", output.ddt])


rule roughness_extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{ROUGH_DIR}/inject/{{rjoint}}/{{jstress}}/traces.bin",
        reference=f"{ROUGH_DIR}/inject/{{rjoint}}/{{jstress}}/reference.bin",
        summary=f"{ROUGH_DIR}/inject/{{rjoint}}/{{jstress}}/summary.json",
        inject_params=f"{ROUGH_DIR}/inject/{{rjoint}}/{{jstress}}/params.json",
    output:
        waves=f"{ROUGH_DIR}/waves/{{rjoint}}/{{jstress}}/waves.json",
        params=f"{ROUGH_DIR}/waves/{{rjoint}}/{{jstress}}/params.json",
        run=f"{ROUGH_DIR}/waves/{{rjoint}}/{{jstress}}/run.json",
    log:
        f"{ROUGH_DIR}/waves/{{rjoint}}/{{jstress}}/log",
    params:
        static=lambda w: study_params.joint_extract_static(config),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        roughness_extract_run(input, output, params.static, log[0], threads, "roughness_waves",
                              f"{wildcards.rjoint}/{wildcards.jstress}")


rule roughness_fit:
    input:
        exe=os.path.join(BIN, "fit-ddt"),
        waves=f"{ROUGH_DIR}/waves/{{rjoint}}/{{jstress}}/waves.json",
        summary=f"{ROUGH_DIR}/inject/{{rjoint}}/{{jstress}}/summary.json",
        inject_params=f"{ROUGH_DIR}/inject/{{rjoint}}/{{jstress}}/params.json",
    output:
        ddt=f"{ROUGH_DIR}/ddt/{{rjoint}}/{{jstress}}/ddt.json",
        params=f"{ROUGH_DIR}/ddt/{{rjoint}}/{{jstress}}/params.json",
        run=f"{ROUGH_DIR}/ddt/{{rjoint}}/{{jstress}}/run.json",
    log:
        f"{ROUGH_DIR}/ddt/{{rjoint}}/{{jstress}}/log",
    params:
        band_fraction=JOINT["band_fraction"],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        roughness_fit_run(input, output, params.band_fraction, log[0], threads, "roughness_ddt",
                          f"{wildcards.rjoint}/{wildcards.jstress}")


rule roughness_joint:
    input:
        compress=f"{ROUGH_DIR}/compress/{{rjoint}}/result.json",
        ddt=expand(f"{ROUGH_DIR}/ddt/{{{{rjoint}}}}/{{s}}/ddt.json", s=JOINT_STRESS),
        waves=expand(f"{ROUGH_DIR}/waves/{{{{rjoint}}}}/{{s}}/waves.json", s=JOINT_STRESS),
        series_ddt=lambda w: roughness_series_files(w.rjoint, "ddt", "ddt.json"),
        series_waves=lambda w: roughness_series_files(w.rjoint, "waves", "waves.json"),
        speeds=joint_speeds_input,
        script=os.path.join(REPO, "pipeline/roughness_summary.py"),
    output:
        summary=f"{ROUGH_DIR}/joints/{{rjoint}}/summary.json",
        run=f"{ROUGH_DIR}/joints/{{rjoint}}/run.json",
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        start = time.monotonic()
        load = lambda path: json.load(open(path))
        s = roughness_summary.joint_summary(
            roughness_params.joint_of(config, wildcards.rjoint), JOINT["stresses_Pa"],
            load(input.compress), [load(p) for p in input.ddt], [load(p) for p in input.waves],
            c_p=joint_speeds(list(input.speeds))[0], frequency_Hz=JOINT["frequency_Hz"],
            width_m=JOINT["width_m"],
            series=[(study_params.joint_stress(JOINT["stresses_Pa"], sl), series_frequency(fl),
                     load(d), load(w)) for (sl, fl), d, w in
                    zip(ROUGH_SERIES_RUNS, input.series_ddt, input.series_waves)])
        stage_runner.write_json_atomic(output.summary, s)
        params = roughness_params.compress_params(config, wildcards.rjoint)
        stage_runner.write_json_atomic(output.run, {
            "stage": "roughness_joint", "case": wildcards.rjoint, "params": params,
            "param_hash": stage_runner.param_hash(params), "git_rev": stage_runner.git_rev(REPO),
            "wall_time_s": time.monotonic() - start, "status": "ok", "metrics": s["metrics"]})
