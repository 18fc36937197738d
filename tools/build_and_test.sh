#!/usr/bin/env bash
# The README's second command: install what is missing, build what the tests run (the srsplan program and
# the test executable; the benchmarks are built by the first command), and run the whole test suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh" srsplan srsplan_tests
cd "$root/build"
ctest --output-on-failure -j"$(nproc)"
