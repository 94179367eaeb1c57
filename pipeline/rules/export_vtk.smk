# ParaView export (pipeline/export_vtk.py, docs/vtk_export.md), on request only: not part of
# rule all, because nothing of the study reads it. `snakemake --cores 2 export_vtk` writes
#   vtk/<case>/packing.vtu          every enabled packing;
#   vtk/<case>/uniaxial.vtu         the uniaxial test's final state (kind bpm packings),
#                                   displacement against the packing;
#   vtk/joint/compress.pvd          the jointed specimen at the wave stresses (time = MPa),
#   vtk/joint/intact.pvd            and the intact copy, displacement against joint/packing;
#   vtk/joint/waves_<s>MPa/waves.pvd  the wave runs' velocity snapshots near the joint (time =
#                                   s); a folder, as the number of snapshots is the run's.
# Included after rock.smk and joint.smk (ROCK_CASES, JOINT_ON, JOINT_STRESS).

VTK_DIR = f"{RESULTS}/vtk"
VTK_TOOL = [os.path.join(REPO, f"pipeline/{m}.py")  # the tool and its modules: a change re-exports
            for m in ("export_vtk", "bpm_state", "contact_forces", "vtk_snapshots")]


def export_vtk_outputs():
    out = expand(f"{VTK_DIR}/{{case}}/packing.vtu", case=CASES)
    out += expand(f"{VTK_DIR}/{{case}}/uniaxial.vtu", case=ROCK_CASES)
    if JOINT_ON:
        out += [f"{VTK_DIR}/joint/compress.pvd", f"{VTK_DIR}/joint/intact.pvd"]
        out += expand(f"{VTK_DIR}/joint/waves_{{jstress}}MPa", jstress=JOINT_STRESS)
    return out


def joint_states(wildcards):
    """compress: the jointed states (states/); intact: the intact copy (states/intact/)."""
    folder = "states" if wildcards.name == "compress" else "states/intact"
    return expand(f"{JOINT_DIR}/compress/{folder}/{{jstress}}MPa.bin", jstress=JOINT_STRESS)


def joint_stress_MPa():
    return [s / 1e6 for s in JOINT["stresses_Pa"]]


rule export_vtk:
    input:
        export_vtk_outputs(),


rule vtk_packing:
    input:
        tool=VTK_TOOL,
        state=f"{RESULTS}/packing/{{case}}/state.bin",
    output:
        f"{VTK_DIR}/{{case}}/packing.vtu",
    log:
        f"{VTK_DIR}/{{case}}/packing.log",
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        '{input.tool[0]} --state {input.state} --out {output} 2> {log}'


rule vtk_uniaxial:
    input:
        tool=VTK_TOOL,
        state=f"{RESULTS}/uniaxial/{{case}}/state.bin",
        reference=f"{RESULTS}/packing/{{case}}/state.bin",
    output:
        f"{VTK_DIR}/{{case}}/uniaxial.vtu",
    log:
        f"{VTK_DIR}/{{case}}/uniaxial.log",
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        '{input.tool[0]} --state {input.state} --reference {input.reference} --out {output} '
        '2> {log}'


rule vtk_joint_compress:
    input:
        tool=VTK_TOOL,
        states=joint_states,
        reference=f"{JOINT_DIR}/packing/state.bin",
    output:
        pvd=f"{VTK_DIR}/joint/{{name}}.pvd",
        vtu=expand(f"{VTK_DIR}/joint/{{{{name}}}}_{{jstress}}MPa.vtu", jstress=JOINT_STRESS),
    log:
        f"{VTK_DIR}/joint/{{name}}.log",
    wildcard_constraints:
        name="compress|intact",
    params:
        times=joint_stress_MPa(),
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        '{input.tool[0]} --state {input.states} --time {params.times} '
        '--reference {input.reference} --series {output.pvd} 2> {log}'


rule vtk_joint_waves:
    input:
        tool=VTK_TOOL,
        snapshots=f"{JOINT_DIR}/inject/{{jstress}}/snapshots.json",
    output:
        directory(f"{VTK_DIR}/joint/waves_{{jstress}}MPa"),
    log:
        f"{VTK_DIR}/joint/waves_{{jstress}}MPa.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.tool[0]} --snapshots {input.snapshots} --series {output}/waves.pvd 2> {log}'
