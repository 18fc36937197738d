#!/usr/bin/env bash
# Configures build-asan/, the one sanitized build: clang-14 with AddressSanitizer, UndefinedBehaviorSanitizer
# and libFuzzer's coverage (-fsanitize=fuzzer-no-link) on the libraries (not the test code), SRSPLAN_FUZZ=ON.
# One compile serves the whole test suite under ASan + UBSan (tools/build_and_test_sanitized.sh, CI) and the fuzz targets
# (tools/fuzz.sh: their Fuzz.* tests and the campaigns); a second, separately instrumented copy of the
# libraries would cost CI as much again. Measured on 2026-12-21 (2-core AMD EPYC, Debian 12, under load),
# CPU seconds of one library file (scene/collision_world.cpp): GCC -Og with ASan + UBSan 27.6, clang-14
# -O1 with the fuzzer coverage too 28.8; the sanitized build costs about what the GCC one did.
# Code from third-party headers has no ASan or UBSan (tools/sanitizer_ignorelist.txt says which and why). The
# test code is compiled without the fuzzer's coverage (the fuzzers do not run it; ASan + UBSan stay on): the
# linker keeps one copy of each inline function, often the test objects' one, so with coverage there the
# libraries' Eigen calls in the test executable ran with libFuzzer's comparison tracing. A test unit also
# compiles in 37 s of CPU instead of 61 s. Not at -O0, for the same reason: it made the tests' planning 1.8x
# slower.
# Executables are linked without PIE: a PIE test executable under ASan spent about 0.2 s of every start
# applying three million relocations, and CTest starts it once per test. The Python module is left out
# (an instrumented extension needs the sanitizer runtime preloaded into the interpreter); its tests run in
# the release build. Extra arguments go to CMake.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$root/build-asan"
if [ -f "$dir/CMakeCache.txt" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++-14$' "$dir/CMakeCache.txt"; then
  echo "configure_sanitized.sh: $dir was configured with another compiler (GCC before 2026-12-21);" \
       "remove that folder and run again" >&2
  exit 2
fi
bash "$root/tools/configure.sh" "$dir" -DCMAKE_BUILD_TYPE=None -DSRSPLAN_BUILD_BENCHMARKS=OFF -DSRSPLAN_BUILD_PYTHON=OFF \
  -DSRSPLAN_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="-O1 -g1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fsanitize-ignorelist=$root/tools/sanitizer_ignorelist.txt" \
  -DSRSPLAN_TEST_CXX_OPTIONS="-fno-sanitize=fuzzer-no-link" \
  -DCMAKE_EXE_LINKER_FLAGS="-no-pie" "$@"
