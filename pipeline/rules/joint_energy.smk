# Where the energy goes at the joint (pipeline/joint_energy.py): the plane-P, non-planar and
# horizontal shares of the transmitted and reflected energy, from the six-stress series' probe
# records. Included after joint.smk; the report reads it.

rule joint_energy:
    input:
        script=os.path.join(REPO, "pipeline/joint_energy.py"),
        reader=os.path.join(REPO, "pipeline/bpm_traces.py"),  # its record reader: a change re-runs
        traces=expand(f"{JOINT_DIR}/inject/{{jstress}}/traces.bin", jstress=JOINT_STRESS),
        reference=expand(f"{JOINT_DIR}/inject/{{jstress}}/reference.bin", jstress=JOINT_STRESS),
        params=expand(f"{JOINT_DIR}/inject/{{jstress}}/params.json", jstress=JOINT_STRESS),
    output:
        f"{JOINT_DIR}/energy/energy.json",
    log:
        f"{JOINT_DIR}/energy/log",
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        '{input.script} --joint-dir ' + JOINT_DIR + ' --stresses ' + ' '.join(JOINT_STRESS) +
        ' --out {output} 2> {log}'
