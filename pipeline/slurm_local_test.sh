#!/usr/bin/env bash
# Run a study through the SLURM profile on a one-node cluster started here, run it again
# locally, and compare the two results databases (docs/slurm.md).
#   pipeline/slurm_local_test.sh                    the quick study (configs/quick.yaml)
#   pipeline/slurm_local_test.sh CONFIG [FILE...]   configs/CONFIG.yaml, then FILEs merged over it
# Everything lives in a temporary folder (printed first): munge's key and socket, slurm.conf,
# the daemons' state and logs, and the two working directories slurm/ and local/. munged,
# slurmctld and slurmd are started in the foreground of this script and stopped (by their pid)
# when it ends, however it ends. Exit codes: 0 the databases agree, 1 they differ, 2 bad
# arguments, 3 a run failed, 4 the cluster did not come up (the daemons' last log lines follow).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd -P)
config="${1:-quick}"
[[ -f "$repo/configs/$config.yaml" ]] || { echo "error: no config configs/$config.yaml" >&2; exit 2; }
shift $(( $# > 0 ? 1 : 0 ))
configs=("$repo/configs/$config.yaml")
for extra in "$@"; do
    [[ -f "$extra" ]] || { echo "error: no config file $extra" >&2; exit 2; }
    configs+=("$(cd "$(dirname "$extra")" && pwd -P)/$(basename "$extra")")
done

# Only this script needs them, so they are not in bootstrap.sh's list.
PACKAGES=(slurmctld slurmd slurm-client munge)
"$repo/pipeline/install_packages.sh" slurm_local_test "${PACKAGES[@]}"

work=$(mktemp -d /tmp/bpmwave-slurm.XXXXXX)
echo "slurm_local_test: working in $work" >&2
pids=()
stop_daemons() {
    local pid
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_daemons EXIT

start_munge() {
    mungekey --create --keyfile="$work/munge.key" 2>/dev/null ||
        dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 status=none
    chmod 600 "$work/munge.key"
    munged --foreground --force --key-file="$work/munge.key" --socket="$work/munge.socket" \
        --pid-file="$work/munged.pid" --log-file="$work/munged.log" \
        --seed-file="$work/munged.seed" 2>>"$work/munged.log" &
    pids+=($!)
}

write_slurm_conf() {
    local node memory
    node=$(hostname -s)
    memory=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
    mkdir -p "$work/ctld" "$work/spool"
    # no cgroups, no accounting database: the least a container needs; Snakemake's SLURM
    # executor falls back from sacct to scontrol for the job states
    cat > "$work/slurm.conf" <<EOF
ClusterName=bpmwave-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
StateSaveLocation=$work/ctld
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
MinJobAge=65533
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

cluster_failed() {
    echo "error: the one-node SLURM cluster did not come up ($1); last log lines:" >&2
    local log
    for log in munged.log slurmctld.log slurmd.log slurmctld.out slurmd.out; do
        [[ -f "$work/$log" ]] && { echo "--- $log" >&2; tail -n 8 "$work/$log" >&2; }
    done
    exit 4
}

start_slurm() {
    export SLURM_CONF="$work/slurm.conf"
    # Snakemake's SLURM executor reads $USER (to guess the account); a container may not set it
    export USER="${USER:-$(id -un)}"
    slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
    pids+=($!)
    slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 &
    pids+=($!)
    local k
    for k in $(seq 60); do
        sleep 1
        for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || cluster_failed "pid $pid exited"; done
        [[ "$(sinfo -h -N -o %t 2>/dev/null)" == idle* ]] && return 0
    done
    cluster_failed "the node is not idle after 60 s: $(sinfo -h -N -o %t 2>&1)"
}

run_study() {  # $1: slurm or local
    local args=(--cores 2)
    # one status check a second, not Snakemake's 0.03 for SLURM: jobs here are seconds long,
    # and a slower poll lets finished jobs pile up (docs/slurm.md)
    [[ "$1" == slurm ]] && args=(--profile "$repo/pipeline/profiles/slurm"
                                 --max-status-checks-per-second 1)
    local start=$SECONDS
    if ! snakemake -s "$repo/Snakefile" -d "$work/$1" "${args[@]}" --configfile "${configs[@]}" \
            >"$work/$1.log" 2>&1; then
        echo "error: the $1 run failed; see $work/$1.log:" >&2
        tail -n 15 "$work/$1.log" >&2
        exit 3
    fi
    echo "slurm_local_test: $1 run done in $((SECONDS - start)) s" >&2
}

compare_databases() {
    /usr/bin/python3 - "$work/slurm" "$work/local" <<'PY'
import glob, sqlite3, sys
# what a run measures of itself, not of the model: the only values allowed to differ
# (wall_time, wall_time_joint, wave_series_wall_time, ..., genesis_time, ns_per_particle_step)
TIMING = "m.name LIKE '%wall_time%' OR m.name IN ('genesis_time', 'ns_per_particle_step')"
def content(workdir):
    [db] = glob.glob(f"{workdir}/results/*/results.sqlite")
    con = sqlite3.connect(db)
    runs = con.execute("SELECT stage, case_name, param_hash, git_rev, status FROM runs "
                       "ORDER BY 1, 2").fetchall()
    metrics = con.execute("SELECT r.stage, r.case_name, m.name, m.value, m.unit FROM metrics m "
                          f"JOIN runs r USING (run_id) WHERE NOT ({TIMING}) "
                          "ORDER BY 1, 2, 3").fetchall()
    return runs, metrics
(a_runs, a_metrics), (b_runs, b_metrics) = content(sys.argv[1]), content(sys.argv[2])
differ = sorted(set(a_metrics) ^ set(b_metrics))
print(f"slurm_local_test: {len(a_runs)} runs and {len(a_metrics)} metrics through SLURM, "
      f"{len(b_runs)} and {len(b_metrics)} locally; {len(differ)} metric rows differ",
      file=sys.stderr)
for row in differ[:20]:
    print("  differs:", row, file=sys.stderr)
sys.exit(0 if a_runs == b_runs and not differ else 1)
PY
}

start_munge
write_slurm_conf
start_slurm
echo "slurm_local_test: cluster up: $(sinfo -h -o '%P %D %c %m %t')" >&2
run_study slurm
run_study local
compare_databases
echo "slurm_local_test: the SLURM and the local databases agree" >&2
