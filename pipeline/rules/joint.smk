# Waves across the compressed joint (Resende et al. 2010, Sect. 2.8, 3-4):
#   joint_packing   the jointed specimen's own BPM packing: the packing of joint.case with
#                   the joint's specimen size (joint.width_m, joint.height_m; see below why
#                   the paper study's is taller than 600 mm);
#   joint_compress  compress mode joint: cut the joint, load the intact copy and the jointed
#                   specimen through the schedule (static tangent stiffness, Figs. 9-10), with
#                   the wave stresses in the schedule so their states are saved, jointed and
#                   intact (states/intact/, the wave runs' reference);
#   joint_inject    per wave stress: static -> dynamic transition and the 15 kHz Ricker pulse,
#                   jointed and intact (dynamic-inject mode joint), keeping both settled states
#                   for the series and the S runs (docs/joint_shear.md#one-transition-per-state);
#   joint_extract   extract-waves mode joint (input, reflected, transmitted, spectra);
#   joint_fit       fit-ddt (K_T, K_R, T, R, energy balance, group delay);
#   joint_summary   the per-stress table, static stiffness beside it, into the results DB;
#   Figs. 16-21.
#
# Why a taller specimen: the bottom strip is held (zero velocity outside the pulse), so the
# wave reflected by the joint comes back off it. At the reflected section (135 mm below the
# joint) that echo follows the reflected wave by 2 (h_joint - 0.135) / c_p: 79 us in the
# paper's 600 mm specimen, less than the 15 kHz Ricker's own length (about 1.8 / f = 120 us),
# so the echo falls inside the reflected window and K_R cannot be isolated. With 800 mm it is
# 126 us and the windows are clean (extract-waves refuses a window reaching the next arrival).
# The paper's geometry: joint.height_m: 0.6 and allow_window_overlap: true (then a warning).
# Included before database.smk, which ingests joint_run_files().
import json
import time

import joint_summary

JOINT = config["joint"]
JOINT_CASE = JOINT["case"]
JOINT_ON = JOINT.get("enabled", True) and JOINT_CASE in config["packings"]
JOINT_STRESS = [study_params.stress_label(s) for s in JOINT["stresses_Pa"]]
JOINT_DIR = f"{RESULTS}/joint"
# static figures, from the compression result alone (rule figure_joint_static)
JOINT_STATIC_FIGS = ["fig06_joint_surface", "fig08_joint_law", "fig09_closure",
                     "fig10_contact_maps"]
JOINT_FIGS = ["fig16_velocity_vectors", "fig17_waveforms", "fig18_reflected_spectra",
              "fig19_transmitted_spectra", "fig20_coefficients", "fig21_stiffness",
              "fig21b_stiffness_frequency"]

# The frequency series (Fig. 21b): the wave runs at other frequencies at a few of the wave
# stresses; the main frequency's runs are the six-stress series' own.
SERIES = JOINT["frequency_series"]
SERIES_RUNS = [(study_params.stress_label(s), study_params.frequency_label(f))
               for s in SERIES["stresses_Pa"] for f in SERIES["frequencies_Hz"]
               if f != JOINT["frequency_Hz"]]
SERIES_DIR = f"{JOINT_DIR}/series"

wildcard_constraints:
    jstress="|".join(re.escape(s) for s in JOINT_STRESS) or "NONE",
    sfreq="|".join(re.escape(f) for _, f in SERIES_RUNS) or "NONE",


def series_files(stage, name):
    return [f"{SERIES_DIR}/{stage}/{s}/{f}/{name}" for s, f in SERIES_RUNS]


def series_frequency(label):
    return next(f for f in SERIES["frequencies_Hz"] if study_params.frequency_label(f) == label)


def joint_outputs():
    if not JOINT_ON:
        return []
    return [f"{RESULTS}/figures/{name}.png"
            for name in JOINT_STATIC_FIGS + JOINT_FIGS + ["fig10b_probe_sections"]] + [
        f"{JOINT_DIR}/energy/energy.json"]


def joint_run_files(wildcards=None):
    if not JOINT_ON:
        return []
    runs = [f"{JOINT_DIR}/packing/run.json", f"{JOINT_DIR}/compress/run.json",
            f"{JOINT_DIR}/summary/run.json"]
    for stage in ("inject", "waves", "ddt"):
        runs += expand(f"{JOINT_DIR}/{stage}/{{jstress}}/run.json", jstress=JOINT_STRESS)
        runs += series_files(stage, "run.json")
    return runs


def joint_speeds_input(wildcards=None):
    """The BPM's measured c_p (resolution study's calibration) when that packing runs."""
    return [speeds_file(JOINT_CASE)] if JOINT_CASE in CASES else []


def joint_speeds(paths):
    if paths:
        with open(paths[0]) as handle:
            s = json.load(handle)
        return float(s["absorb_cp_m_s"]), float(s["absorb_cs_m_s"]), "calibration run"
    return float(JOINT["c_p_m_s"]), float(JOINT["c_s_m_s"]), "parameter joint.c_p_m_s"


rule joint_packing:
    input:
        exe=os.path.join(BIN, "packing"),
    output:
        state=f"{JOINT_DIR}/packing/state.bin",
        report=f"{JOINT_DIR}/packing/report.json",
        params=f"{JOINT_DIR}/packing/params.json",
        run=f"{JOINT_DIR}/packing/run.json",
    log:
        f"{JOINT_DIR}/packing/log",
    params:
        resolved=lambda w: study_params.joint_packing_params(config),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    run:
        stage_runner.run_stage(
            stage="joint_packing", case=JOINT_CASE, executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.report, repo_dir=REPO, threads=threads,
            args=["--out", output.state, "--report", output.report])


rule joint_compress:
    input:
        exe=os.path.join(BIN, "compress"),
        state=f"{JOINT_DIR}/packing/state.bin",
    output:
        result=f"{JOINT_DIR}/compress/result.json",
        states=expand(f"{JOINT_DIR}/compress/states/{{jstress}}MPa.bin", jstress=JOINT_STRESS),
        intact=expand(f"{JOINT_DIR}/compress/states/intact/{{jstress}}MPa.bin", jstress=JOINT_STRESS),
        params=f"{JOINT_DIR}/compress/params.json",
        run=f"{JOINT_DIR}/compress/run.json",
    log:
        f"{JOINT_DIR}/compress/log",
    params:
        resolved=lambda w: study_params.joint_compress_params(config),
    # the longest single job, and nothing else can run beside it: both cores
    threads: 2
    resources:
        mem_mb=4000,
        runtime=120,
    run:
        stage_runner.run_stage(
            stage="joint_compress", case=JOINT_CASE, executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.result, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--out-dir", os.path.dirname(output.result)])


rule joint_inject:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{JOINT_DIR}/compress/states/{{jstress}}MPa.bin",
        reference=f"{JOINT_DIR}/compress/states/intact/{{jstress}}MPa.bin",
        speeds=joint_speeds_input,
    output:
        traces=f"{JOINT_DIR}/inject/{{jstress}}/traces.bin",
        reference=f"{JOINT_DIR}/inject/{{jstress}}/reference.bin",
        snapshots=f"{JOINT_DIR}/inject/{{jstress}}/snapshots.json",
        # the states as the transition left them, for the frequency series and the S runs
        settled=f"{JOINT_DIR}/inject/{{jstress}}/settled.bin",
        settled_reference=f"{JOINT_DIR}/inject/{{jstress}}/settled_reference.bin",
        summary=f"{JOINT_DIR}/inject/{{jstress}}/summary.json",
        params=f"{JOINT_DIR}/inject/{{jstress}}/params.json",
        run=f"{JOINT_DIR}/inject/{{jstress}}/run.json",
    log:
        f"{JOINT_DIR}/inject/{{jstress}}/log",
    params:
        # declared, so that a change re-runs the job; the speeds come from an input
        static=lambda w: study_params.joint_inject_static(config, w.jstress),
        fallback_speeds=[JOINT["c_p_m_s"], JOINT["c_s_m_s"]],  # used when the BPM is not run
    # both cores for one run: 1.9x on two threads, where two one-thread runs side by side
    # contend for memory bandwidth (49 ns per ball-step each, against 35 ns alone)
    threads: 2
    resources:
        mem_mb=2000,
        runtime=30,
    run:
        c_p, c_s, source = joint_speeds(list(input.speeds))
        p = study_params.joint_inject_params(params.static, c_p, c_s)
        stage_runner.run_stage(
            stage="joint_inject", case=f"{JOINT_CASE}/{wildcards.jstress}", executable=input.exe,
            params=p, params_path=output.params, run_path=output.run, log_path=log[0],
            metrics_json=output.summary, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--reference-state", input.reference,
                  "--traces", output.traces, "--reference-traces", output.reference,
                  "--snapshots", output.snapshots, "--summary", output.summary,
                  "--settled-state", output.settled,
                  "--settled-reference-state", output.settled_reference])


rule joint_extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{JOINT_DIR}/inject/{{jstress}}/traces.bin",
        reference=f"{JOINT_DIR}/inject/{{jstress}}/reference.bin",
        summary=f"{JOINT_DIR}/inject/{{jstress}}/summary.json",
        inject_params=f"{JOINT_DIR}/inject/{{jstress}}/params.json",
    output:
        waves=f"{JOINT_DIR}/waves/{{jstress}}/waves.json",
        params=f"{JOINT_DIR}/waves/{{jstress}}/params.json",
        run=f"{JOINT_DIR}/waves/{{jstress}}/run.json",
    log:
        f"{JOINT_DIR}/waves/{{jstress}}/log",
    params:
        static=lambda w: study_params.joint_extract_static(config),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        with open(input.summary) as h:
            summary = json.load(h)
        with open(input.inject_params) as h:
            ip = json.load(h)
        p = study_params.joint_extract_params(params.static, summary["joint_height_m"],
                                              ip["absorb_cp_m_s"])
        stage_runner.run_stage(
            stage="joint_waves", case=f"{JOINT_CASE}/{wildcards.jstress}", executable=input.exe,
            params=p, params_path=output.params, run_path=output.run, log_path=log[0],
            metrics_json=output.waves, repo_dir=REPO, threads=threads,
            args=["--traces", input.traces, "--reference", input.reference,
                  "--out", output.waves])


rule joint_fit:
    input:
        exe=os.path.join(BIN, "fit-ddt"),
        waves=f"{JOINT_DIR}/waves/{{jstress}}/waves.json",
        summary=f"{JOINT_DIR}/inject/{{jstress}}/summary.json",
        inject_params=f"{JOINT_DIR}/inject/{{jstress}}/params.json",
    output:
        ddt=f"{JOINT_DIR}/ddt/{{jstress}}/ddt.json",
        params=f"{JOINT_DIR}/ddt/{{jstress}}/params.json",
        run=f"{JOINT_DIR}/ddt/{{jstress}}/run.json",
    log:
        f"{JOINT_DIR}/ddt/{{jstress}}/log",
    params:
        band_fraction=JOINT["band_fraction"],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        with open(input.summary) as h:
            summary = json.load(h)
        with open(input.inject_params) as h:
            ip = json.load(h)
        p = {"rho_kg_m3": summary["rho_continuum_kg_m3"], "c_p_m_s": ip["absorb_cp_m_s"],
             "band_fraction": params.band_fraction}
        stage_runner.run_stage(
            stage="joint_ddt", case=f"{JOINT_CASE}/{wildcards.jstress}", executable=input.exe,
            params=p, params_path=output.params, run_path=output.run, log_path=log[0],
            metrics_json=output.ddt, repo_dir=REPO, threads=threads,
            args=["--waves", input.waves, "--out", output.ddt])


def series_inputs():
    """(stress, frequency, ddt, run, waves) paths of the whole frequency series; the main
    frequency's entries are the six-stress series' runs."""
    out = []
    for s in SERIES["stresses_Pa"]:
        label = study_params.stress_label(s)
        for f in SERIES["frequencies_Hz"]:
            if f == JOINT["frequency_Hz"]:
                base = [f"{JOINT_DIR}/{stage}/{label}" for stage in ("ddt", "inject", "waves")]
            else:
                fl = study_params.frequency_label(f)
                base = [f"{SERIES_DIR}/{stage}/{label}/{fl}" for stage in ("ddt", "inject", "waves")]
            out.append((s, f, f"{base[0]}/ddt.json", f"{base[1]}/run.json", f"{base[2]}/waves.json"))
    return out


rule joint_summary:
    input:
        compress=f"{JOINT_DIR}/compress/result.json",
        ddt=expand(f"{JOINT_DIR}/ddt/{{jstress}}/ddt.json", jstress=JOINT_STRESS),
        inject=expand(f"{JOINT_DIR}/inject/{{jstress}}/summary.json", jstress=JOINT_STRESS),
        inject_runs=expand(f"{JOINT_DIR}/inject/{{jstress}}/run.json", jstress=JOINT_STRESS),
        waves=expand(f"{JOINT_DIR}/waves/{{jstress}}/waves.json", jstress=JOINT_STRESS),
        series=[path for run in series_inputs() for path in run[2:]],
        speeds=joint_speeds_input,
        script=os.path.join(REPO, "pipeline/joint_summary.py"),
    output:
        summary=f"{JOINT_DIR}/summary/summary.json",
        run=f"{JOINT_DIR}/summary/run.json",
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        start = time.monotonic()
        load = lambda path: json.load(open(path))
        series = [(s, f, load(d), load(r), load(w)) for s, f, d, r, w in series_inputs()]
        c_p = joint_speeds(list(input.speeds))[0]
        s = joint_summary.joint_summary(
            JOINT["stresses_Pa"], load(input.compress), [load(p) for p in input.ddt],
            [load(p) for p in input.inject], [load(p) for p in input.inject_runs],
            [load(p) for p in input.waves], series=series, c_p=c_p, width_m=JOINT["width_m"])
        stage_runner.write_json_atomic(output.summary, s)
        params = {"stresses_Pa": list(JOINT["stresses_Pa"]), "frequency_series": dict(SERIES)}
        stage_runner.write_json_atomic(output.run, {
            "stage": "joint_summary", "case": JOINT_CASE, "params": params,
            "param_hash": stage_runner.param_hash(params), "git_rev": stage_runner.git_rev(REPO),
            "wall_time_s": time.monotonic() - start, "status": "ok", "metrics": s["metrics"]})
