#!/usr/bin/env bash
# Install the Debian packages bpmwave needs (only if some are missing), then build.
#   pipeline/bootstrap.sh              everything: the library, the executables, tests, benchmark
#   pipeline/bootstrap.sh TARGET...    only these targets (the main job builds its executables)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake ninja-build g++ libeigen3-dev libfftw3-dev nlohmann-json3-dev libsqlite3-dev
          libgtest-dev libbenchmark-dev libcli11-dev snakemake python3-matplotlib python3-numpy
          python3-jsonschema python3-yaml python3-pytest python3-meshio sqlite3)

pipeline/install_packages.sh bootstrap "${PACKAGES[@]}"

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 ${1:+--target "$@"}
