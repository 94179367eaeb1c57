# The joint's figures (Figs. 8-10 from the compression result, 16-21b from the joint summary,
# 10b from one wave run's sections); joint.smk lists them in JOINT_STATIC_FIGS and JOINT_FIGS.
# Included after joint.smk.

rule figure_joint:
    input:
        script=os.path.join(REPO, "pipeline/figures/{jfig}.py"),
        helper=os.path.join(REPO, "pipeline/figures/joint_compress_data.py"),
        summary=f"{JOINT_DIR}/summary/summary.json",
    output:
        report(f"{RESULTS}/figures/{{jfig}}.png", caption="../report/figure.rst",
               category="Joint: waves"),
    wildcard_constraints:
        jfig="|".join(JOINT_FIGS),
    log:
        f"{RESULTS}/figures/{{jfig}}.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --joint-dir ' + JOINT_DIR + ' --summary {input.summary} --out {output} 2> {log}'


rule figure_joint_static:
    input:
        script=os.path.join(REPO, "pipeline/figures/{sfig}.py"),
        helper=os.path.join(REPO, "pipeline/figures/joint_compress_data.py"),
        compress=f"{JOINT_DIR}/compress/result.json",
    output:
        report(f"{RESULTS}/figures/{{sfig}}.png", caption="../report/figure.rst",
               category="Joint: static"),
    wildcard_constraints:
        sfig="|".join(JOINT_STATIC_FIGS),
    log:
        f"{RESULTS}/figures/{{sfig}}.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --compress {input.compress} --out {output} 2> {log}'


# Fig. 10b reads one wave run's sections, so it waits for that run (Figs. 6, 8, 9, 10a do not).
rule figure_joint_sections:
    input:
        script=os.path.join(REPO, "pipeline/figures/fig10b_probe_sections.py"),
        helper=os.path.join(REPO, "pipeline/figures/joint_compress_data.py"),
        compress=f"{JOINT_DIR}/compress/result.json",
        packing=f"{JOINT_DIR}/packing/report.json",
        params=f"{JOINT_DIR}/inject/{JOINT_STRESS[0]}/params.json",
        summary=f"{JOINT_DIR}/inject/{JOINT_STRESS[0]}/summary.json",
    output:
        report(f"{RESULTS}/figures/fig10b_probe_sections.png", caption="../report/figure.rst",
               category="Joint: static"),
    log:
        f"{RESULTS}/figures/fig10b_probe_sections.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --compress {input.compress} --wave-label ' + JOINT_STRESS[0] +
        ' --out {output} 2> {log}'
