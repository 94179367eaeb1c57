#!/usr/bin/env bash
# Build, then run every test: the C++ tests through ctest, then the Python/pipeline tests.
set -euo pipefail
cd "$(dirname "$0")/.."

pipeline/bootstrap.sh
ctest --test-dir build --output-on-failure
# Debian's interpreter on purpose: the pipeline uses only Debian's Python packages.
/usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python
