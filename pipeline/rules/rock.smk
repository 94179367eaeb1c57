# The synthetic rock (docs/genesis.md): uniaxial compression of every kind bpm packing
# (Sect. 2.3, Fig. 4). The packing itself is built by rule packing.

ROCK_CASES = [c for c in CASES if study_params.is_bpm(config, c)]


def uniaxial_params(config):
    u = config["uniaxial"]
    return {"mode": "uniaxial", "stresses_Pa": list(u["stresses_Pa"]),
            "equilibrium_ratio": u["equilibrium_ratio"], "damping": u["damping"],
            "max_steps_per_increment": u["max_steps_per_increment"],
            "static_solver": u["static_solver"], "load_predictor": u["load_predictor"],
            "allow_unconverged": u["allow_unconverged"]}


def rock_outputs():
    return [f"{RESULTS}/figures/uniaxial.png"] if ROCK_CASES else []


def rock_run_files(wildcards=None):
    return expand(f"{RESULTS}/uniaxial/{{case}}/run.json", case=ROCK_CASES)


rule uniaxial:
    input:
        exe=os.path.join(BIN, "compress"),
        state=f"{RESULTS}/packing/{{case}}/state.bin",
    output:
        result=f"{RESULTS}/uniaxial/{{case}}/result.json",
        state=f"{RESULTS}/uniaxial/{{case}}/state.bin",
        params=f"{RESULTS}/uniaxial/{{case}}/params.json",
        run=f"{RESULTS}/uniaxial/{{case}}/run.json",
    log:
        f"{RESULTS}/uniaxial/{{case}}/log",
    params:
        resolved=lambda w: uniaxial_params(config),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    run:
        stage_runner.run_stage(
            stage="uniaxial", case=wildcards.case, executable=input.exe,
            params=params.resolved, params_path=output.params, run_path=output.run,
            log_path=log[0], metrics_json=output.result, repo_dir=REPO, threads=threads,
            args=["--state", input.state, "--out-dir", os.path.dirname(output.result)])


rule figure_uniaxial:
    input:
        script=os.path.join(REPO, "pipeline/figures/uniaxial.py"),
        results=expand(f"{RESULTS}/uniaxial/{{case}}/result.json", case=ROCK_CASES),
    output:
        report(f"{RESULTS}/figures/uniaxial.png", caption="../report/figure.rst",
               category="Synthetic rock"),
    log:
        f"{RESULTS}/figures/uniaxial.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --out {output} {input.results} 2> {log}'
