#!/bin/bash
# Mutation check of the test suite (not part of pipeline/test.sh): five deliberate bugs,
# applied one at a time to a scratch copy of the committed tree, each rebuilt and run
# through ctest; prints which tests failed for each. A bug that no test catches is a gap.
#
#   tests/mutation/run_mutations.sh [scratch-dir] [ctest args...]
#
# The scratch copy (default /tmp/bpmwave-mutations) is made from `git archive HEAD`, so
# uncommitted changes are not in it; it is configured and built once, and each mutation
# rebuilds only what it touches. Extra arguments go to ctest (e.g. -R 'Joint|Ddt' to
# restrict the run). Takes a rebuild plus a ctest run per mutation (an hour or more on
# 2 shared cores for the whole suite).
#
# Last run (the tree of commit b602a5c, full ctest, 286 tests, 2026-12-24), what caught each:
#   dashpot impedance 2 % off: AbsorbingBoundary and AbsorbingPeriodic P wave, LinearInterface;
#   DDT impedance 2 % off: FlatJoint DDT fit, LinearInterface, LinearInterfaceShear;
#   ks on the joint law's second branch: GoldenLaws, JointLawStep;
#   a band's last per-contact contact dropped: 24 tests (StepForces x3, collisions x4, energy,
#     absorbing x4, flat joint x2, genesis, hexagonal elasticity, joint, parallel bond x2, ...);
#   Ricker amplitude doubled: 14 tests (absorbing x5, JointDynamic x2, PeriodicWaves, WaveSpeed x6).
set -euo pipefail
repo=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
scratch=${1:-/tmp/bpmwave-mutations}
shift || true
ctest_args=("$@")
rm -rf "$scratch"
mkdir -p "$scratch/src"
git -C "$repo" archive HEAD | tar -x -C "$scratch/src"
cd "$scratch/src"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > "$scratch/configure.log"
cmake --build build -j1 > "$scratch/build-base.log"

# name | file | exact text | replacement
mutations=(
  "dashpot impedance 2 % off|kernels/src/core/boundary.cpp|const double zn = bc.bf_depth * a.rho * a.c_p * width;|const double zn = 1.02 * bc.bf_depth * a.rho * a.c_p * width;"
  "DDT impedance 2 % off|kernels/src/analysis/ddt_analysis.cpp|const double Z = p.rho * p.c_p;|const double Z = 1.02 * p.rho * p.c_p;"
  "joint law: ks on the second branch|kernels/include/bpm/laws/joint_bilinear.hpp|const double ks = p.ks * (hard ? p.d_kf : p.d_ki);|const double ks = hard ? p.ks : p.ks * p.d_ki;"
  "force sweep: a band's last per-contact contact dropped|kernels/src/sweep/sweep.cpp|const int count = static_cast<int>(std::min(kGroup, nk - g));|const int count = static_cast<int>(std::min(kGroup, nk - g)) - (g + kGroup >= nk);"
  "Ricker amplitude doubled|kernels/src/scenarios/wave.cpp|return amplitude * (1.0 - 2.0 * a * a) * std::exp(-a * a);|return 2.0 * amplitude * (1.0 - 2.0 * a * a) * std::exp(-a * a);"
)

summary="$scratch/summary.txt"
: > "$summary"
k=0
for entry in "${mutations[@]}"; do
  k=$((k + 1))
  IFS='|' read -r name file from to <<< "$entry"
  cp "$file" "$file.orig"
  /usr/bin/python3 - "$file" "$from" "$to" <<'PY'
import sys
path, old, new = sys.argv[1:]
text = open(path).read()
if text.count(old) != 1:
    sys.exit(f"mutation text found {text.count(old)} times in {path}: {old}")
open(path, "w").write(text.replace(old, new))
PY
  log="$scratch/mutation-$k"
  if cmake --build build -j1 > "$log.build.log" 2>&1; then
    (cd build && ctest --output-on-failure "${ctest_args[@]}" > "$log.ctest.log" 2>&1) || true
    failed=$(grep -E '^\s+[0-9]+ - .* \((Failed|Timeout|SEGFAULT|Subprocess aborted)\)' \
               "$log.ctest.log" | sed -E 's/^ *[0-9]+ - //' | paste -sd ';' - || true)
    [ -n "$failed" ] || failed="NONE (not caught)"
  else
    failed="(does not build: see $log.build.log)"
  fi
  mv "$file.orig" "$file"
  touch "$file"  # newer than its objects, so the next build restores it
  printf '%s: %s\n' "$name" "$failed" | tee -a "$summary"
done
cmake --build build -j1 > "$scratch/build-restore.log"
echo "summary: $summary"
