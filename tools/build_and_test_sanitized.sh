#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (into build-asan/:
# the srsplan program and the test executable, nothing else) after installing what is missing. Any
# sanitizer report fails the test it occurs in. .ci/run runs it after the README's test command.
# -Og, not -O1: on 2 cores the build took 334 s instead of about 440 s and the tests 177 s instead of
# 146 s (measured 2026-12-18). Executables are linked without PIE: a PIE test executable under ASan
# spent about 0.2 s of every start applying three million relocations, and CTest starts it once per
# test. The Python module is left out (SRSPLAN_BUILD_PYTHON=OFF): an instrumented extension needs the
# sanitizer runtime preloaded into the interpreter, and its tests run in the release build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/install_deps.sh"
bash "$root/tools/configure.sh" "$root/build-asan" -DCMAKE_BUILD_TYPE=None -DSRSPLAN_BUILD_BENCHMARKS=OFF -DSRSPLAN_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="-Og -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-no-pie"
cmake --build "$root/build-asan" -j"$(nproc)" --target srsplan srsplan_tests
cd "$root/build-asan"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --output-on-failure -j"$(nproc)"
