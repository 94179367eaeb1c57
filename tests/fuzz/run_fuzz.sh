#!/usr/bin/env bash
# Builds the reader fuzz harness with AddressSanitizer and UBSan against only
# the sources load_state and load_traces need (a few objects, rebuilt only when changed), and
# runs it:  tests/fuzz/run_fuzz.sh [inputs = 10000] [seed = 1]
# Any sanitizer report aborts the run (halt_on_error, no UB recovery).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${BPM_FUZZ_DIR:-build/fuzz}
mkdir -p "$out"
flags=(-std=c++20 -O1 -g -march=native -Wno-psabi -fno-omit-frame-pointer
       -fsanitize=address,undefined -fno-sanitize-recover=undefined -Ikernels/include -Ikernels/src/core)
# each object is rebuilt only when its source or a header is newer
objects=()
for src in tests/fuzz/fuzz_readers.cpp kernels/src/core/{io,io_values,params,laws,state}.cpp; do
  obj="$out/$(basename "$src" .cpp).o"
  newest=$(ls -t "$src" kernels/include/bpm/*/*.hpp \
           kernels/src/core/io_values.hpp tests/fuzz/*.hpp | head -1)
  if [[ ! -f "$obj" || "$newest" -nt "$obj" ]]; then g++ "${flags[@]}" -c "$src" -o "$obj"; fi
  objects+=("$obj")
done
g++ "${flags[@]}" "${objects[@]}" -o "$out/fuzz_readers_asan"
ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$out/fuzz_readers_asan" "${1:-10000}" "${2:-1}"
