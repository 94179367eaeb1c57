# bpmwave study pipeline: packing -> wave injection -> wave extraction -> results DB -> figures.
# Run with `snakemake --cores 2` (paper study) or override keys with
# `snakemake --cores 2 --configfile configs/quick.yaml` (merged over the paper defaults).
import os
import re
import sys

from snakemake.utils import validate

# Absolute so that `snakemake -d OTHER_DIR` still finds the default config and helpers.
configfile: os.path.join(workflow.basedir, "configs/paper.yaml")
# `snakemake --report results/<name>/snakemake-report.html`: the figures and tables marked
# report(...) in the rules, with the captions of pipeline/report/
report: "pipeline/report/workflow.rst"

# Reject misspelt keys, wrong types and out-of-range values before any job is scheduled.
validate(config, "pipeline/schema/config.schema.yaml")

sys.path.insert(0, os.path.join(workflow.basedir, "pipeline"))
import study_params
import stage_runner

study_params.check_consistency(config)

REPO = workflow.basedir
RESULTS = f"results/{config['name']}"
BIN = os.path.join(REPO, config["bin_dir"])
CASES = study_params.enabled_cases(config)  # packings with enabled: false are skipped
FREQS = [study_params.frequency_label(f) for f in config["waves"]["frequencies_Hz"]]

wildcard_constraints:
    case="|".join(re.escape(c) for c in CASES),
    freq="|".join(re.escape(f) for f in FREQS),

include: "pipeline/rules/packing.smk"
include: "pipeline/rules/waves.smk"
include: "pipeline/rules/resolution.smk"  # before database.smk: it adds run records
include: "pipeline/rules/speed_estimators.smk"  # after resolution.smk, before database.smk
include: "pipeline/rules/shear_resolution.smk"  # S waves in the packings; after resolution.smk
include: "pipeline/rules/rock.smk"  # before database.smk: it adds run records
include: "pipeline/rules/rock_seeds.smk"  # on request only: `snakemake rock_seeds`, not in all
include: "pipeline/rules/joint.smk"  # before database.smk: it adds run records
include: "pipeline/rules/joint_series.smk"  # the frequency series' runs (joint.smk's summary reads them)
include: "pipeline/rules/joint_figures.smk"
include: "pipeline/rules/roughness.smk"  # on request only: `snakemake roughness`, not in all
include: "pipeline/rules/roughness_series.smk"  # its frequency series
include: "pipeline/rules/roughness_report.smk"  # its database, figures, report and target
include: "pipeline/rules/joint_energy.smk"
include: "pipeline/rules/joint_shear.smk"  # S waves across the joint; before database.smk
include: "pipeline/rules/verification.smk"  # before database.smk: it adds run records
include: "pipeline/rules/database.smk"
include: "pipeline/rules/figures.smk"
include: "pipeline/rules/report.smk"
include: "pipeline/rules/export_vtk.smk"  # on request only: `snakemake export_vtk`, not in all

rule all:
    input:
        f"{RESULTS}/results.sqlite",
        f"{RESULTS}/figures/wave_speed_vs_frequency.png",
        resolution_outputs(),  # Figs. 11-15, Table 1 and the c_p / lambda/d table
        speed_estimator_outputs(),  # c_p by six travel-time estimators (speed_estimators.smk)
        rock_outputs(),  # Fig. 4 (uniaxial), when a kind bpm packing is enabled
        joint_outputs(),  # Figs. 16-21: waves across the compressed joint (joint.smk)
        joint_shear_outputs(),  # Figs. 2b, 22: S waves across the joint (joint_shear.smk)
        verification_outputs(),  # absorbing top and linear-interface DDT (verification.smk)
        f"{RESULTS}/report.md",  # every figure and headline number beside the paper's (report.smk)
