#!/usr/bin/env bash
# Reproduce a study end to end: build, then run the pipeline.
#   pipeline/reproduce.sh                 the paper study (configs/paper.yaml)
#   pipeline/reproduce.sh quick           the small study of configs/quick.yaml
#   pipeline/reproduce.sh quick ARGS...   ARGS go to snakemake (e.g. -n, or a target file)
# Safe to run again after the job was killed: a lock that no live Snakemake holds is removed
# and the jobs the kill interrupted are re-run (--rerun-incomplete); finished jobs are kept.
# BPMWAVE_SKIP_BOOTSTRAP=1 skips pipeline/bootstrap.sh (a machine already set up and built).
set -euo pipefail
cd "$(dirname "$0")/.."
config="${1:-paper}"
[[ -f "configs/$config.yaml" ]] || { echo "error: no config configs/$config.yaml" >&2; exit 2; }
shift $(( $# > 0 ? 1 : 0 ))

# pid of a Snakemake process whose working directory is this one, if any: Snakemake runs in
# its working directory (-d changes into it), and only such a process can hold its lock.
live_snakemake_here() {
    local here proc args first
    here=$(pwd -P)
    for proc in /proc/[0-9]*; do
        [[ "${proc#/proc/}" == "$$" ]] && continue
        [[ "$(readlink "$proc/cwd" 2>/dev/null)" == "$here" ]] || continue
        # (2> first: the process may be gone by now, and its cmdline with it)
        mapfile -d '' args 2>/dev/null < "$proc/cmdline" || continue
        # /usr/bin/snakemake is a Python script: argv is "python3 /usr/bin/snakemake ..."
        first="${args[0]:-}"
        if [[ "${first##*/}" == snakemake || "${args[1]:-}" == */snakemake ]]; then
            echo "${proc#/proc/}"
            return 0
        fi
    done
    return 1
}

# After a kill (SIGKILL, OOM, a lost node) .snakemake/locks stays behind and every later run
# refuses to start; remove it only when no Snakemake is running here (docs/recovery.md).
recover_stale_lock() {
    [[ -d .snakemake/locks ]] && [[ -n "$(ls -A .snakemake/locks)" ]] || return 0
    local pid
    if pid=$(live_snakemake_here); then
        echo "error: .snakemake/locks is held by a running snakemake (pid $pid) in $(pwd -P);" \
             "not starting a second one" >&2
        exit 3
    fi
    echo "reproduce.sh: removing the stale lock .snakemake/locks left by a killed run" \
         "(no snakemake is running in $(pwd -P)); interrupted jobs will be re-run" >&2
    snakemake --unlock --cores 1 --configfile "configs/$config.yaml" >/dev/null
}

# the study needs the five executables only; pipeline/test.sh builds the tests too
[[ "${BPMWAVE_SKIP_BOOTSTRAP:-0}" == 1 ]] ||
    pipeline/bootstrap.sh packing compress dynamic-inject extract-waves fit-ddt
recover_stale_lock
# ARGS before --configfile, which would take every following word as a config file.
# --scheduler greedy: Snakemake's default ILP scheduler solves a linear program each time jobs
# finish; with 200 jobs on 2 cores that costs more than it saves (measured side by side: the
# paper study 822 -> 790 s, the quick one 132 -> 113 s, the same bytes in every artefact).
# --force-use-threads: Snakemake 7 otherwise runs every `run:` job in a new Python process that
# parses the whole workflow again, about 1.3 s a job, where most of ours take 0.03-0.3 s (the
# quick study: 113 -> 32 s). Our run blocks only build parameters, start an executable and write
# JSON, which threads can do side by side (pipeline/stage_runner.py).
exec snakemake --cores 2 --scheduler greedy --force-use-threads --rerun-incomplete "$@" \
    --configfile "configs/$config.yaml"
