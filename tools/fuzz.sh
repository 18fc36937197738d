#!/usr/bin/env bash
# The fuzz targets (tests/fuzz) built with clang, libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer.
#   tools/fuzz.sh build                builds them into build-asan/, the sanitized build CI tests in
#                                      (tools/configure_sanitized.sh: the libraries instrumented for coverage)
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
      ik)
        # One solver per input (the 129th byte picks it, tests/fuzz/ik_fuzzer.cpp): the seeds are the corpus's
        # poses with each selector value 0-15 (every solver of a registry of up to 16), and the length stays 129 so that mutations keep picking one solver.
        mkdir -p "$out/seeds129"
        for f in "$root/tests/fuzz/corpus/ik"/*; do
          for ((i = 0; i < 16; ++i)); do
            { head -c 128 "$f"; printf "\\$(printf '%03o' "$i")"; } > "$out/seeds129/$(basename "$f")_$i"
          done
        done
        seeds=("$out/seeds129"); extra=(-max_len=129 -len_control=0) ;;
      *) echo "fuzz.sh: unknown target '$target'" >&2; exit 2 ;;
    esac
    # -max_total_time is a safety stop only (two days); the campaign ends after RUNS inputs. SRSPLAN_FUZZ_NICE
    # (default 19) and SRSPLAN_FUZZ_TIMEOUT (libFuzzer's wall-clock hang limit, default 60 s; raise it to pause
    # a campaign with SIGSTOP without a false hang) adjust the run.
    # -report_slow_units=1 lists inputs over 1 s of wall time (on a loaded machine mostly waits for a core).
    ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" SRSPLAN_FUZZ_SLOW_S=1 \
      nice -n "${SRSPLAN_FUZZ_NICE:-19}" "$exe" -runs="$runs" -seed=1 -timeout="${SRSPLAN_FUZZ_TIMEOUT:-60}" -report_slow_units=1 -rss_limit_mb=4096 \
      -max_total_time=172800 -print_final_stats=1 -artifact_prefix="$out/" "${extra[@]}" \
      "$out/corpus" "${seeds[@]}" "$root/tests/fuzz/regressions/$target" > "$build/campaign_$target.log" 2>&1
    ;;
  *) echo "usage: tools/fuzz.sh build | test | campaign TARGET RUNS" >&2; exit 2 ;;
esac
