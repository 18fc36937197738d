#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (clang-14, into build-asan/:
# tools/configure_sanitized.sh) after installing what is missing, the fuzz targets' bounded runs (Fuzz.*:
# SRSPLAN_FUZZ_RUNS inputs each, a verdict by count) included. Any sanitizer report fails the test it
# occurs in. .ci/run runs it after the README's test command.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/install_deps.sh"
bash "$root/tools/configure_sanitized.sh"
cmake --build "$root/build-asan" -j"$(nproc)" --target srsplan srsplan_tests
cd "$root/build-asan"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --output-on-failure -j"$(nproc)"
