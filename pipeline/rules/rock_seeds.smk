# The rock's realization scatter (docs/genesis.md#realization-scatter), on request only:
# `pipeline/reproduce.sh paper rock_seeds`, not in all. Every kind bpm packing is built again
# with each seed of rock_seeds.seeds, all its other keys as they are, and given the study's
# uniaxial test and the resolution study's P runs at all its frequencies; the summary sets these
# rocks beside the study's own. Included after resolution.smk and rock.smk.
import rock_seeds

SEEDS_DIR = f"{RESULTS}/rock_seeds"
ROCK_SEEDS = [str(s) for s in config["rock_seeds"]["seeds"]]
SEED_FREQ_LABELS = FREQS  # the resolution study's, as its directories name them


def seed_rock_files(name):
    """`name` (packing/report.json, waves/{freq}/waves.json, ...) of every rebuilt rock, at
    every frequency when it names one."""
    freq = {"freq": SEED_FREQ_LABELS} if "{freq}" in name else {}
    return expand(f"{SEEDS_DIR}/{{case}}/seed{{seed}}/{name}", case=ROCK_CASES, seed=ROCK_SEEDS,
                  **freq)


def seed_summary_args():
    """LOSS_THRESHOLD N, then CASE SEED PACKING_REPORT UNIAXIAL_RESULT, N INJECT params and N
    WAVES for the study's own rocks and the rebuilt ones (pipeline/rock_seeds.py)."""
    args = [str(config["resolution"]["loss_threshold"]), str(len(SEED_FREQ_LABELS))]
    for case in ROCK_CASES:
        args += [case, str(config["packings"][case].get("seed", 1)), *own_rock_files(case)]
        for seed in ROCK_SEEDS:
            base = f"{SEEDS_DIR}/{case}/seed{seed}"
            args += [case, seed, f"{base}/packing/report.json", f"{base}/uniaxial/result.json",
                     *[f"{base}/inject/{label}/params.json" for label in SEED_FREQ_LABELS],
                     *[f"{base}/waves/{label}/waves.json" for label in SEED_FREQ_LABELS]]
    return args


def own_rock_files(case):
    """The study's own rock: its packing report, uniaxial result and resolution-study runs."""
    return [f"{RESULTS}/packing/{case}/report.json", f"{RESULTS}/uniaxial/{case}/result.json",
            *[f"{RESULTS}/inject/{case}/{label}/params.json" for label in SEED_FREQ_LABELS],
            *[f"{RESULTS}/waves/{case}/{label}/waves.json" for label in SEED_FREQ_LABELS]]


rule rock_seed_packing:
    input:
        exe=os.path.join(BIN, "packing"),
    output:
        state=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/packing/state.bin",
        report=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/packing/report.json",
        params=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/packing/params.json",
        run=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/packing/run.json",
    log:
        f"{SEEDS_DIR}/{{case}}/seed{{seed}}/packing/log",
    wildcard_constraints:
        seed=r"\d+",
    params:
        resolved=lambda w: dict(study_params.packing_params(config, w.case), seed=int(w.seed)),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    run:
        stage_runner.run_stage(
            stage="packing", case=f"{wildcards.case}/seed{wildcards.seed}", executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.report, repo_dir=REPO, threads=threads,
            args=["--out", output.state, "--report", output.report])


rule rock_seed_uniaxial:
    input:
        exe=os.path.join(BIN, "compress"),
        state=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/packing/state.bin",
    output:
        result=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/uniaxial/result.json",
        state=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/uniaxial/state.bin",
        params=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/uniaxial/params.json",
        run=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/uniaxial/run.json",
    log:
        f"{SEEDS_DIR}/{{case}}/seed{{seed}}/uniaxial/log",
    wildcard_constraints:
        seed=r"\d+",
    params:
        resolved=lambda w: uniaxial_params(config),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    run:
        stage_runner.run_stage(
            stage="uniaxial", case=f"{wildcards.case}/seed{wildcards.seed}", executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.result, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--out-dir", os.path.dirname(output.result)])


# The resolution study's P runs, with its absorbing speeds: the boundary needs the rock's c_p only
# roughly (it takes up the wave after it has passed the sections), and the arrivals between
# sections do not depend on it.
rule rock_seed_inject:
    input:
        exe=os.path.join(BIN, "dynamic-inject"),
        state=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/packing/state.bin",
        report=lambda w: speeds_file(w.case),
    output:
        traces=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/inject/{{freq}}/traces.bin",
        summary=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/inject/{{freq}}/summary.json",
        params=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/inject/{{freq}}/params.json",
        run=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/inject/{{freq}}/run.json",
    log:
        f"{SEEDS_DIR}/{{case}}/seed{{seed}}/inject/{{freq}}/log",
    wildcard_constraints:
        seed=r"\d+",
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
            stage="inject", case=f"{wildcards.case}/seed{wildcards.seed}/{wildcards.freq}",
            executable=input.exe,
            params=study_params.inject_params(params.static, report),
            params_path=output.params, run_path=output.run, log_path=log[0],
            metrics_json=output.summary, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--traces", output.traces, "--summary", output.summary])


rule rock_seed_extract:
    input:
        exe=os.path.join(BIN, "extract-waves"),
        traces=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/inject/{{freq}}/traces.bin",
    output:
        waves=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/waves/{{freq}}/waves.json",
        params=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/waves/{{freq}}/params.json",
        run=f"{SEEDS_DIR}/{{case}}/seed{{seed}}/waves/{{freq}}/run.json",
    log:
        f"{SEEDS_DIR}/{{case}}/seed{{seed}}/waves/{{freq}}/log",
    wildcard_constraints:
        seed=r"\d+",
    params:
        resolved=lambda w: study_params.extract_params(config),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        stage_runner.run_stage(
            stage="waves", case=f"{wildcards.case}/seed{wildcards.seed}/{wildcards.freq}",
            executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.waves, repo_dir=REPO, threads=threads,
            args=["--traces", input.traces, "--out", output.waves])


rule rock_seeds_database:
    input:
        tool=os.path.join(REPO, "pipeline/bpmwave_db.py"),
        helpers=os.path.join(REPO, "pipeline/db_query.py"),
        runs=[f"{RESULTS}/{stage}/{c}/run.json" for c in ROCK_CASES for stage in ("packing", "uniaxial")]
        + [f"{RESULTS}/{stage}/{c}/{label}/run.json"
           for c in ROCK_CASES for stage in ("inject", "waves") for label in SEED_FREQ_LABELS]
        + seed_rock_files("packing/run.json") + seed_rock_files("uniaxial/run.json")
        + seed_rock_files("inject/{freq}/run.json") + seed_rock_files("waves/{freq}/run.json"),
    output:
        f"{SEEDS_DIR}/results.sqlite",
    log:
        f"{SEEDS_DIR}/results.sqlite.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{input.tool} ingest --db {output} {input.runs} 2> {log}"


rule rock_seeds_summary:
    input:
        script=os.path.join(REPO, "pipeline/rock_seeds.py"),
        # the modules it imports: a change to one writes the summary again
        modules=[os.path.join(REPO, f"pipeline/{m}.py")
                 for m in ("resolution_summary", "stage_runner", "study_params")],
        own=[f for c in ROCK_CASES for f in own_rock_files(c)],
        reports=seed_rock_files("packing/report.json"),
        results=seed_rock_files("uniaxial/result.json"),
        injects=seed_rock_files("inject/{freq}/params.json"),
        waves=seed_rock_files("waves/{freq}/waves.json"),
    output:
        json=f"{SEEDS_DIR}/summary.json",
        md=f"{SEEDS_DIR}/summary.md",
    log:
        f"{SEEDS_DIR}/summary.log",
    params:
        rocks=seed_summary_args(),
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "/usr/bin/python3 {input.script} {output.json} {output.md} {params.rocks} 2> {log}"


def checked_rock_seeds(wildcards):
    """The target's outputs, once its seeds pass the cross-key check (a seed that is a packing's
    own: one line naming the key). An input function, so the check is made only when the target
    is asked for. With no kind bpm packing enabled there is no rock to rebuild: nothing to do."""
    rock_seeds.check_rock_seeds(config)
    return [f"{SEEDS_DIR}/summary.md", f"{SEEDS_DIR}/results.sqlite"] if ROCK_CASES else []


rule rock_seeds:
    input:
        checked_rock_seeds,
