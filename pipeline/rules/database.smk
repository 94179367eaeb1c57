# Stage 4: gather every run.json of the study into one SQLite database (rebuilt whole each time).

def all_run_files(wildcards=None):
    runs = expand(f"{RESULTS}/packing/{{case}}/run.json", case=CASES)
    for stage in ("inject", "waves"):
        runs += expand(f"{RESULTS}/{stage}/{{case}}/{{freq}}/run.json", case=CASES, freq=FREQS)
    runs += rock_run_files()  # uniaxial tests of the BPM (rock.smk)
    runs += joint_run_files()  # waves across the compressed joint (joint.smk)
    runs += joint_shear_run_files()  # S waves across it (joint_shear.smk)
    runs += verification_run_files()  # absorbing top, linear interfaces (verification.smk)
    runs += speed_estimator_run_files()  # c_p by six estimators (speed_estimators.smk)
    return runs + resolution_run_files()  # summaries and calibration runs (resolution.smk)

rule database:
    input:
        tool=os.path.join(REPO, "pipeline/bpmwave_db.py"),
        helpers=os.path.join(REPO, "pipeline/db_query.py"),  # the tool's own code: a change re-ingests
        runs=all_run_files(),
    output:
        f"{RESULTS}/results.sqlite",
    log:
        f"{RESULTS}/results.sqlite.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.tool} ingest --db {output} {input.runs} 2> {log}'
