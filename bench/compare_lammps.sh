#!/usr/bin/env bash
# bpmwave's time step against LAMMPS on the same lattice: the 90 x 600 mm
# hexagonal lattice of bench_step (34,840 disks, 103,347 bonds), 1 and 2 threads.
#   bench/compare_lammps.sh [ROUNDS]        (default 3)
# Environment: BUILD (default build), OUT (default $BUILD/bench-lammps),
# STEPS_BONDS and STEPS_GRANULAR (LAMMPS steps per run), MIN_TIME (s per
# bench_step run). Not part of the tests: it installs Debian's lammps and
# takes some minutes.
#
# Three codes, each run ROUNDS times, interleaved (round after round, each
# round all codes at 1 then 2 threads), so that a change in the load of a
# shared machine falls on all of them alike:
#   lammps-bonds     atom_style bond, bond_style harmonic K = kn/2 (LAMMPS's
#                    E = K (r - r0)^2, checked below), fix nve: point masses,
#                    no shear, no rotation, no contacts - a lower bound;
#   lammps-granular  atom_style hybrid sphere bond, the same bonds plus
#                    pair gran/hooke/history (kn, ks, friction 0.5, no damping)
#                    on every bonded pair, fix nve/sphere disc: normal, shear
#                    with history and rotation, the work bpmwave's contacts do
#                    (the contact adds to the bond in compression, so its normal
#                    stiffness there is 2 kn; the cost is the same);
#   bpmwave          bench_step's BM_StepHexLattice (with its wave-test
#                    boundaries: a Ricker wave enters at the bottom).
# Debian's LAMMPS is built with MPI and without the OPENMP package; when
# that is so, "2 threads" is 2 MPI ranks (domain decomposition, 1 x 2),
# which the summary says. Printed: ns per particle-step (LAMMPS's loop time,
# bench_step's counter) per round, median and minimum, the ratio
# bpmwave/LAMMPS of the medians, the CPU model and the load.
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS="${1:-3}"
BUILD="${BUILD:-build}"
OUT="${OUT:-$BUILD/bench-lammps}"
STEPS_BONDS="${STEPS_BONDS:-4000}"
STEPS_GRANULAR="${STEPS_GRANULAR:-1000}"
MIN_TIME="${MIN_TIME:-5}"
KN=6.2e10 KS=2.48e10 DT=5e-8
SKIN=6.65e-5       # bpmwave's default, 0.1 r
OVERLAP=1e-5       # relative: every bonded pair of the granular run overlaps

pipeline/install_packages.sh compare_lammps lammps python3
# the build bootstrap.sh makes, if there is none yet; then only bench_step
[[ -f "$BUILD/build.ninja" ]] || pipeline/bootstrap.sh
cmake --build "$BUILD" --target bench_step >/dev/null
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
BENCH="$(cd "$BUILD" && pwd)/bin/bench_step"

# Threads in LAMMPS: its OPENMP package if this build has it, else MPI ranks.
if lmp -h | sed -n '/^Installed packages/,/^List of/p' | grep -qw OPENMP; then
    LMP_PARALLEL=omp
else
    LMP_PARALLEL=mpi
fi
MPIRUN=(mpirun --bind-to none)   # bpmwave's OpenMP threads are not bound either
[[ $(id -u) -ne 0 ]] || MPIRUN+=(--allow-run-as-root)

# The lattice from bpmwave's own generator, then the LAMMPS data files.
BPM_BENCH_DUMP="$OUT/lattice.txt" "$BENCH"
bench/lattice_to_lammps.py "$OUT/lattice.txt" "$OUT" "$KN" "$OVERLAP"
MASS=$(awk 'NR == 2 {print $4}' "$OUT/lattice.txt")

# LAMMPS's harmonic bond is E = K (r - r0)^2 (the 1/2 inside K): with
# K = kn/2 a bond stretched by 1e-8 m pulls with kn * 1e-8 = 620 N.
cat >"$OUT/two.data" <<EOF
two bonded atoms

2 atoms
1 atom types
1 bonds
1 bond types

-0.01 0.01 xlo xhi
-0.01 0.01 ylo yhi
-0.001 0.001 zlo zhi

Masses

1 $MASS

Atoms # bond

1 1 1 0.0 0.0 0.0
2 1 1 0.00133001 0.0 0.0

Bond Coeffs

1 $(/usr/bin/python3 -c "print($KN / 2)") 0.00133

Bonds

1 1 1 2
EOF
cat >"$OUT/in.two" <<EOF
units si
dimension 2
boundary f f p
atom_style bond
bond_style harmonic
read_data $OUT/two.data
comm_modify cutoff 0.004
variable f equal -fx[2]
run 0
print "BOND_FORCE \${f}"
EOF
force=$(lmp -in "$OUT/in.two" -log none | awk '/^BOND_FORCE/ {print $2}')
/usr/bin/python3 -c "import sys; f = $force; sys.exit(abs(f / ($KN * 1e-8) - 1) > 1e-6)" ||
    { echo "compare_lammps: bond force $force N, not kn * 1e-8: K = kn/2 is wrong" >&2; exit 1; }
echo "bond convention: K = kn/2 gives $force N for a 1e-8 m stretch (kn * 1e-8 = 620 N)"

# Both inputs: 2-D, SI, bpmwave's dt and skin, the neighbour check every
# 10 steps as bpmwave's; thermo only at the start and the end. The ghost
# cutoff covers the bonds across the MPI domains.
common="units si
dimension 2
boundary f f p
comm_modify cutoff 0.004
neighbor $SKIN bin
neigh_modify delay 0 every 10 check yes
timestep $DT"
cat >"$OUT/in.bonds" <<EOF
$common
atom_style bond
bond_style harmonic
read_data $OUT/bonds.data
fix move all nve
fix plane all enforce2d
thermo $STEPS_BONDS
run $STEPS_BONDS
EOF
# special_bonds 1 1 1: bonded pairs stay in the pair list (weight 0, the
# default, would drop them), so every bond is also a granular contact.
cat >"$OUT/in.granular" <<EOF
$common
atom_style hybrid sphere bond
bond_style harmonic
read_data $OUT/granular.data
set type 1 mass $MASS
special_bonds lj/coul 1.0 1.0 1.0
pair_style gran/hooke/history $KN $KS 0.0 0.0 0.5 0
pair_coeff * *
comm_modify vel yes
fix move all nve/sphere disc
fix plane all enforce2d
compute contacts all contact/atom
compute mean_contacts all reduce ave c_contacts
thermo_style custom step ke c_mean_contacts
thermo $STEPS_GRANULAR
run $STEPS_GRANULAR
EOF

# ns per particle-step of one LAMMPS run, from its "Loop time" line.
run_lammps() {  # variant threads round
    local log="$OUT/$1-t$2-r$3.log" cmd=(lmp)
    if [[ $2 -gt 1 && $LMP_PARALLEL == mpi ]]; then cmd=("${MPIRUN[@]}" -np "$2" lmp); fi
    if [[ $LMP_PARALLEL == omp ]]; then cmd+=(-sf omp -pk omp "$2"); fi
    OMP_NUM_THREADS="$2" "${cmd[@]}" -in "$OUT/in.$1" -log "$log" -screen none
    # wall, then CPU ns (wall x LAMMPS's "% CPU use", the mean over its ranks)
    awk '/^Loop time of/ {ns = $4 / ($9 * $12) * 1e9}
         /% CPU use/ {printf "%.2f\t%.2f", ns, ns * $1 / 100}' "$log"
}
run_bpmwave() {  # threads round
    local json="$OUT/bpmwave-t$1-r$2.json"
    OMP_NUM_THREADS="$1" "$BENCH" --benchmark_filter="^BM_StepHexLattice/$1/" \
        --benchmark_min_time="$MIN_TIME" --benchmark_format=json >"$json" 2>/dev/null
    # wall, then CPU ns (bench_step's CPU time is its main thread's only)
    /usr/bin/python3 -c "import json, sys; b = json.load(open(sys.argv[1]))['benchmarks'][0]; \
print(f\"{b['ns_per_particle_step']:.2f}\t{b['cpu_time'] * 1e3 / b['particles']:.2f}\")" "$json"
}

results="$OUT/results.tsv"
printf 'round\tcode\tthreads\tns_per_particle_step\tcpu_ns\tload_1min\n' >"$results"
for round in $(seq 1 "$ROUNDS"); do
    for threads in 1 2; do
        for code in lammps-bonds lammps-granular bpmwave; do
            if [[ $code == bpmwave ]]; then ns=$(run_bpmwave "$threads" "$round")
            else ns=$(run_lammps "${code#lammps-}" "$threads" "$round"); fi
            load=$(cut -d' ' -f1 /proc/loadavg)
            printf '%s\t%s\t%s\t%s\t%s\n' "$round" "$code" "$threads" "$ns" "$load" | tee -a "$results"
        done
    done
done

# The granular run's mean contacts per atom at its end: all 2 x bonds / atoms
# (5.93) means every bonded pair was computed as an overlapping contact.
contacts=$(awk '/^Step/ {getline; getline; print $3}' "$OUT/granular-t1-r1.log")
bonds=$(awk 'NR == 1 {printf "%.4f", 2 * $4 / $2}' "$OUT/lattice.txt")

/usr/bin/python3 - "$results" "$LMP_PARALLEL" "$contacts" "$bonds" <<'EOF'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
by, cpu_by = {}, {}
for r in rows:
    by.setdefault((r["code"], int(r["threads"])), []).append(float(r["ns_per_particle_step"]))
    cpu_by.setdefault((r["code"], int(r["threads"])), []).append(float(r["cpu_ns"]))
cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
loads = [float(r["load_1min"]) for r in rows]
print(f"\nCPU: {cpu}, {sum(1 for l in open('/proc/cpuinfo') if l.startswith('processor'))} cores; "
      f"load average during the runs {min(loads):.1f} to {max(loads):.1f}")
print("LAMMPS threads: " + ("OPENMP package (-sf omp)" if sys.argv[2] == "omp" else
      "MPI ranks (Debian's LAMMPS has no OPENMP package)"))
print(f"granular contacts per atom at the end: {sys.argv[3]} (2 x bonds / atoms = {sys.argv[4]})\n")
print("ns per particle-step, per round; median, min; ratio bpmwave/LAMMPS of the medians")
width = 7 * len(rows) // 6 + 2  # room for every round's figure
print(f"{'code':<16} {'thr':>3}  {'rounds':<{width}} {'median':>7} {'min':>7} {'bpm/this':>8}")
for threads in (1, 2):
    bpm = statistics.median(by[("bpmwave", threads)])
    for code in ("lammps-bonds", "lammps-granular", "bpmwave"):
        v = by[(code, threads)]
        med = statistics.median(v)
        ratio = f"{bpm / med:8.3f}" if code != "bpmwave" else f"{'':8}"
        print(f"{code:<16} {threads:>3}  {' '.join(f'{x:.1f}' for x in v):<{width}} "
              f"{med:7.1f} {min(v):7.1f} {ratio}")
# One thread: the CPU time too, which a shared machine's load changes less
# than the wall time (it still shares the caches and the memory bus).
print("\n1 thread, CPU ns per particle-step; median, min; ratio bpmwave/LAMMPS")
bpm = statistics.median(cpu_by[("bpmwave", 1)])
for code in ("lammps-bonds", "lammps-granular", "bpmwave"):
    v = cpu_by[(code, 1)]
    med = statistics.median(v)
    ratio = f"{bpm / med:8.3f}" if code != "bpmwave" else ""
    print(f"{code:<16} {'1':>3}  {' '.join(f'{x:.1f}' for x in v):<{width}} {med:7.1f} {min(v):7.1f} {ratio}")
print()
for code in ("lammps-bonds", "lammps-granular", "bpmwave"):
    one, two = (statistics.median(by[(code, t)]) for t in (1, 2))
    print(f"{code}: speed-up of 2 threads over 1: {one / two:.2f}")
EOF
