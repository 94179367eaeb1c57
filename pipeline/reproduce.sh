#!/usr/bin/env bash
# Reproduce a study end to end: build, then run the pipeline.
#   pipeline/reproduce.sh          the paper study (configs/paper.yaml)
#   pipeline/reproduce.sh quick    the small study of configs/quick.yaml
set -euo pipefail
cd "$(dirname "$0")/.."
config="${1:-paper}"
[[ -f "configs/$config.yaml" ]] || { echo "error: no config configs/$config.yaml" >&2; exit 2; }

pipeline/bootstrap.sh
exec snakemake --cores 2 --configfile "configs/$config.yaml"
