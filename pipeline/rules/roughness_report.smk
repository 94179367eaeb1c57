# The roughness study's database, figures and report, and its target `roughness`
# (docs/roughness_study.md). Included after roughness.smk and roughness_series.smk.

rule roughness_database:
    input:
        tool=os.path.join(REPO, "pipeline/bpmwave_db.py"),
        helpers=os.path.join(REPO, "pipeline/db_query.py"),
        runs=expand(f"{ROUGH_DIR}/joints/{{j}}/run.json", j=ROUGH_JOINTS),
    output:
        f"{ROUGH_DIR}/results.sqlite",
    log:
        f"{ROUGH_DIR}/results.sqlite.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{input.tool} ingest --db {output} {input.runs} 2> {log}"


rule roughness_figure:
    input:
        summaries=expand(f"{ROUGH_DIR}/joints/{{j}}/summary.json", j=ROUGH_JOINTS),
        script=os.path.join(REPO, "pipeline/figures/{rfig}.py"),
    output:
        report(f"{ROUGH_DIR}/figures/{{rfig}}.png", caption="../report/roughness_figure.rst",
               category="Roughness study"),
    log:
        f"{ROUGH_DIR}/figures/{{rfig}}.log",
    wildcard_constraints:
        rfig="|".join(ROUGH_FIGS),
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "/usr/bin/python3 {input.script} {output} {input.summaries} 2> {log}"


rule roughness_report:
    input:
        summaries=expand(f"{ROUGH_DIR}/joints/{{j}}/summary.json", j=ROUGH_JOINTS),
        figures=expand(f"{ROUGH_DIR}/figures/{{f}}.png", f=ROUGH_FIGS),
        db=f"{ROUGH_DIR}/results.sqlite",
        script=os.path.join(REPO, "pipeline/report_roughness.py"),
    output:
        f"{ROUGH_DIR}/report.md",
    log:
        f"{ROUGH_DIR}/report.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "/usr/bin/python3 {input.script} {output} {input.summaries} 2> {log}"


rule roughness:
    input:
        f"{ROUGH_DIR}/report.md",
