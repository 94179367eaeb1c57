#!/usr/bin/env bash
# Cost per particle-step of the hexagonal lattice against its size: about
# 35k, 140k, 560k and 1.1M disks (the 90 x 600 mm lattice scaled 1, 2, 4, 4
# times in width and 1, 2, 4, 8 in height), on 1 and 2 threads, beside a
# STREAM-like copy in L3 (8 MiB arrays) and in DRAM (512 MiB arrays); and,
# on 1 thread, the lattice 60 mm high (3,417 disks), whose state fits in L2.
#   bench/size_scan.sh [ROUNDS]      (default 3)
# Environment: BUILD (default build), OUT (default $BUILD/bench-size),
# MIN_TIME (s per benchmark, default 3). Not part of the tests.
#
# Each round is one bench_step process that runs every size at 1 then 2
# threads, then the copies, so rounds interleave on a shared machine; the
# table gives the median over rounds (and the minimum). From the data layout
# the step moves about BYTES_PER_STEP bytes per particle (see below); the
# table turns each time into the bandwidth it implies and sets it beside the
# copy's, so one can see whether the step is bound by memory.
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS="${1:-3}"
BUILD="${BUILD:-build}"
OUT="${OUT:-$BUILD/bench-size}"
MIN_TIME="${MIN_TIME:-3}"
# Bytes read + written per particle-step in the octet path of the lattice,
# counting the write-allocate read of every array written without being
# read first (docs/speed.md#what-limits-the-step):
#   per ball  x y vx vy omega radius theta inv_mass inv_inertia (72 B read),
#             boundary flag (1), x y theta vx vy omega written (48),
#             resultant fx fy moment written (24 + 24 write-allocate),
#             accumulators read and cleared (24 + 24), the neighbour check
#             every 10 steps (32 / 10): 220 B;
#   per contact (3 per ball)  shear force read and written (16), bond flag
#             (2), its share of a 48-byte octet record of 8 contacts (6): 72 B.
BYTES_PER_STEP=292

[[ -f "$BUILD/build.ninja" ]] || pipeline/bootstrap.sh
cmake --build "$BUILD" --target bench_step >/dev/null
mkdir -p "$OUT"

for round in $(seq 1 "$ROUNDS"); do
    echo "round $round of $ROUNDS (load $(cut -d' ' -f1-3 /proc/loadavg))" >&2
    # OMP_NUM_THREADS=2: the team exists; each benchmark sets its own count
    OMP_NUM_THREADS=2 "$BUILD/bin/bench_step" \
        --benchmark_filter='^BM_StepHexLatticeSize/|^BM_StepHexLatticeShort/|^BM_Copy/' \
        --benchmark_min_time="$MIN_TIME" --benchmark_format=json \
        >"$OUT/round-$round.json" 2>/dev/null
done

/usr/bin/python3 - "$OUT" "$ROUNDS" "$BYTES_PER_STEP" <<'EOF'
import json, re, statistics, sys
out, rounds, bytes_per_step = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
step, copy, particles, short, short_n = {}, {}, {}, [], 0
for r in range(1, rounds + 1):
    for b in json.load(open(f"{out}/round-{r}.json"))["benchmarks"]:
        m = re.match(r"BM_StepHexLatticeSize/threads:(\d)/scale:(\d+)", b["name"])
        if m:
            key = (int(m[2]), int(m[1]))
            step.setdefault(key, []).append(b["ns_per_particle_step"])
            particles[key[0]] = int(b["particles"])
        if b["name"].startswith("BM_StepHexLatticeShort/1/"):
            short.append(b["ns_per_particle_step"])
            short_n = int(b["particles"])
        m = re.match(r"BM_Copy/threads:(\d)/MiB:(\d+)", b["name"])
        if m:
            copy.setdefault((int(m[2]), int(m[1])), []).append(b["bytes_per_second"] * 1e-9)
cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
print(f"CPU: {cpu}; {rounds} rounds, median (min); GB/s implied = {bytes_per_step:.0f} B / ns")
print(f"{'scale':>5} {'disks':>9} | {'1 thread ns':>14} {'GB/s':>5} | {'2 threads ns':>14} {'GB/s':>5} | 1t/2t")
for scale in sorted(particles):
    cells = []
    for t in (1, 2):
        v = step[(scale, t)]
        med = statistics.median(v)
        cells.append(f"{med:7.2f} ({min(v):5.2f}) {bytes_per_step / med:5.1f}")
    one, two = (statistics.median(step[(scale, t)]) for t in (1, 2))
    print(f"{scale:>5} {particles[scale]:>9} | {cells[0]} | {cells[1]} | {one / two:5.2f}")
if short:
    med = statistics.median(short)
    print(f"{'60 mm':>5} {short_n:>9} | {med:7.2f} ({min(short):5.2f}) {bytes_per_step / med:5.1f} |")
print("\nSTREAM copy, GB/s (16 B per element as STREAM counts; x1.5 with the write-allocate read)")
for mib in sorted({k[0] for k in copy}):
    cells = []
    for t in (1, 2):
        v = copy[(mib, t)]
        med = statistics.median(v)
        cells.append(f"{t} thread{'s' if t > 1 else ' '} {med:5.1f} (max {max(v):5.1f}, x1.5 {1.5 * med:5.1f})")
    print(f"{mib:>4} MiB arrays: " + " | ".join(cells))
EOF
