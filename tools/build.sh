#!/usr/bin/env bash
# Configures and builds srsplan (Release) into build/ after installing what is missing. With arguments,
# builds only those targets (e.g. `srsplan srsplan_tests`); without, everything, the benchmarks included.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/install_deps.sh"
bash "$root/tools/configure.sh" "$root/build" -DCMAKE_BUILD_TYPE=Release
if [ $# -gt 0 ]; then
  cmake --build "$root/build" -j"$(nproc)" --target "$@"
else
  cmake --build "$root/build" -j"$(nproc)"
fi
