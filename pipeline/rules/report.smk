# Stage 6: the reproduction report (results/<name>/report.md) and the two figures that
# need no study run of their own: Fig. 2 (DDT curves) and Fig. 3 (the BPM packing).


rule figure_ddt_curves:
    input:
        script=os.path.join(REPO, "pipeline/figures/ddt_curves.py"),
    output:
        report(f"{RESULTS}/figures/fig02_ddt_curves.png", caption="../report/figure.rst",
               category="Joint: waves"),
    log:
        f"{RESULTS}/figures/fig02_ddt_curves.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --out {output} 2> {log}'


rule figure_packing:
    input:
        script=os.path.join(REPO, "pipeline/figures/packing_map.py"),
        state=lambda w: f"{RESULTS}/packing/{ROCK_CASES[0]}/state.bin",
    output:
        report(f"{RESULTS}/figures/fig03_packing.png", caption="../report/figure.rst",
               category="Synthetic rock"),
    log:
        f"{RESULTS}/figures/fig03_packing.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --state {input.state} --out {output} 2> {log}'


def report_figures():
    figures = [f"{RESULTS}/figures/wave_speed_vs_frequency.png",
               f"{RESULTS}/figures/fig02_ddt_curves.png"]
    if ROCK_CASES:
        figures.append(f"{RESULTS}/figures/fig03_packing.png")
    return (figures + resolution_outputs() + speed_estimator_outputs() + rock_outputs()
            + joint_outputs() + joint_shear_outputs())


rule report:
    input:
        script=os.path.join(REPO, "pipeline/report.py"),
        # the modules it imports: a change to one re-writes the report
        modules=[os.path.join(REPO, f"pipeline/{m}.py")
                 for m in ("report_rows", "report_joint", "report_joint_shear", "joint_summary",
                           "joint_shear_summary", "verification_params",
                           "report_speed_estimators", "resolution_tables",
                           "resolution_summary")],
        db=f"{RESULTS}/results.sqlite",
        figures=report_figures(),
        verification=verification_outputs(),  # its table, read from the summary
    output:
        report=report(f"{RESULTS}/report.md", caption="../report/report_md.rst",
                      category="Reproduction report"),
        config=f"{RESULTS}/config.resolved.json",
    log:
        f"{RESULTS}/report.log",
    resources:
        mem_mb=1000,
        runtime=10,
    run:
        stage_runner.write_json_atomic(output.config, dict(config))
        shell('{input.script} --results ' + RESULTS +
              ' --config-json {output.config} --out {output.report} 2> {log}')
