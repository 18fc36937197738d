#!/usr/bin/env bash
# The fuzz targets (tests/fuzz) built with clang, libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer.
#   tools/fuzz.sh build                builds them into build-asan/, the sanitized build CI tests in
#                                      (tools/configure_sanitized.sh: everything instrumented for coverage)
#   tools/fuzz.sh test                 builds, then runs their CTest tests (Fuzz.*: SRSPLAN_FUZZ_RUNS inputs
#                                      each from the seed corpus; FuzzReplay.*: the corpus and regressions)
#   tools/fuzz.sh campaign TARGET RUNS runs TARGET (scenario, urdf or ik) for RUNS inputs, niced, one process;
#                                      an input over 1 s of CPU time fails (tests/fuzz/fuzz_support.h: CPU, not
#                                      wall time, which a loaded or niced process cannot keep), one over 60 s of
#                                      wall time is a hang; the log and the final counts go to
#                                      build-asan/campaign_TARGET.log, what it finds to build-asan/campaign_TARGET/
# A crash, a leak or a broken property writes the input to build-asan/campaign_TARGET/crash-*: copy it to
# tests/fuzz/regressions/TARGET/ (FuzzReplay.TARGET then replays it in every build) and fix the cause.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-asan"
what="${1:-build}"

configure_and_build() {
  bash "$root/tools/install_deps.sh"
  bash "$root/tools/configure_sanitized.sh"
  cmake --build "$build" -j"$(nproc)" --target srsplan_fuzz_scenario srsplan_fuzz_urdf srsplan_fuzz_ik \
    srsplan_replay_scenario srsplan_replay_urdf srsplan_replay_ik
}

case "$what" in
  build) configure_and_build ;;
  test)
    configure_and_build
    cd "$build"
    ctest --output-on-failure -j"$(nproc)" -R '^Fuzz'
    ;;
  campaign)
    target="${2:?usage: tools/fuzz.sh campaign scenario|urdf|ik RUNS}"
    runs="${3:?usage: tools/fuzz.sh campaign TARGET RUNS}"
    exe="$build/tests/fuzz/srsplan_fuzz_$target"
    [ -x "$exe" ] || { echo "fuzz.sh: build first (tools/fuzz.sh build)" >&2; exit 2; }
    out="$build/campaign_$target"
    extra=()
    mkdir -p "$out/corpus"
    case "$target" in
      scenario) seeds=("$root/scenarios" "$root/tests/fuzz/corpus/scenario") ;;
      urdf) seeds=("$root/meshes/iiwa14/urdf" "$root/meshes/gripper_2f85/urdf" "$root/meshes/m6_bolt/urdf"
                   "$root/tests/fuzz/corpus/urdf") ;;
      ik) seeds=("$root/tests/fuzz/corpus/ik"); extra=(-max_len=128) ;;
      *) echo "fuzz.sh: unknown target '$target'" >&2; exit 2 ;;
    esac
    # -max_total_time is a safety stop only (two days); the campaign ends after RUNS inputs.
    # -report_slow_units=1 lists inputs over 1 s of wall time (on a loaded machine mostly waits for a core).
    ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" SRSPLAN_FUZZ_SLOW_S=1 \
      nice -n 19 "$exe" -runs="$runs" -seed=1 -timeout=60 -report_slow_units=1 -rss_limit_mb=4096 \
      -max_total_time=172800 -print_final_stats=1 -artifact_prefix="$out/" "${extra[@]}" \
      "$out/corpus" "${seeds[@]}" "$root/tests/fuzz/regressions/$target" > "$build/campaign_$target.log" 2>&1
    ;;
  *) echo "usage: tools/fuzz.sh build | test | campaign TARGET RUNS" >&2; exit 2 ;;
esac
