# Fuzz targets (libFuzzer's LLVMFuzzerTestOneInput) for the three inputs srsplan takes from outside: the
# scenario loader, the URDF loader and the IK solvers. Every build replays their seed corpora and every
# regression input with replay_main.cpp (CTest: FuzzReplay.*). With SRSPLAN_FUZZ=ON (clang, everything
# compiled with -fsanitize=fuzzer-no-link plus the sanitizers; tools/fuzz.sh) they are also linked with
# libFuzzer, and CTest runs each for SRSPLAN_FUZZ_RUNS inputs from its corpus (Fuzz.*): a verdict by count,
# not by time; a crash, a leak or a broken property fails the test (libFuzzer's wall-clock timeout is off;
# an input over 30 s of CPU time fails as a hang, fuzz_support.h).
# 8,000 inputs each in CI's sanitized build. CPU seconds for 5,000 inputs from the seed corpus, measured on
# 2026-12-21 under load: ik 22.8, scenario 9.8, urdf 1.8; so about 36, 16 and 3 s for 8,000.
set(SRSPLAN_FUZZ_RUNS 8000 CACHE STRING "Inputs each fuzz target runs in its CTest test (SRSPLAN_FUZZ=ON)")
set(srsplan_fuzz_libs_scenario srsplan::scenario)
set(srsplan_fuzz_libs_urdf srsplan::ik)
set(srsplan_fuzz_libs_ik srsplan::ik)
set(srsplan_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
# Seed corpora: the shipped scenarios and URDFs themselves, and a few more inputs each in corpus/.
set(srsplan_fuzz_seeds_scenario ${PROJECT_SOURCE_DIR}/scenarios ${srsplan_fuzz_dir}/corpus/scenario)
set(srsplan_fuzz_seeds_urdf ${PROJECT_SOURCE_DIR}/meshes/iiwa14/urdf ${PROJECT_SOURCE_DIR}/meshes/gripper_2f85/urdf
                            ${PROJECT_SOURCE_DIR}/meshes/m6_bolt/urdf ${srsplan_fuzz_dir}/corpus/urdf)
set(srsplan_fuzz_seeds_ik ${srsplan_fuzz_dir}/corpus/ik)
foreach(target scenario urdf ik)
  foreach(kind replay fuzz)
    if(kind STREQUAL "fuzz" AND NOT SRSPLAN_FUZZ)
      continue()
    endif()
    set(exe srsplan_${kind}_${target})
    if(kind STREQUAL "replay")
      add_executable(${exe} ${target}_fuzzer.cpp replay_main.cpp)
    else()
      add_executable(${exe} ${target}_fuzzer.cpp)
      target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    endif()
    # GTest only for tests/test_support.h's headers (the bundled iiwa, the DH oracle).
    target_link_libraries(${exe} PRIVATE ${srsplan_fuzz_libs_${target}} GTest::gtest)
    # (test_support.h also names the srsplan program; these targets never run it.)
    target_compile_definitions(${exe} PRIVATE SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              SRSPLAN_BINARY="$<TARGET_FILE:srsplan>")
    srsplan_warnings(${exe})
    # Built with the test executable, so that `--target srsplan_tests` builds everything CTest runs.
    add_dependencies(srsplan_tests ${exe})
  endforeach()
  add_test(NAME FuzzReplay.${target}
           COMMAND srsplan_replay_${target} ${srsplan_fuzz_seeds_${target}} ${srsplan_fuzz_dir}/regressions/${target})
  if(SRSPLAN_FUZZ)
    # New inputs go to the build folder, never into the committed corpus; -seed makes the mutations repeatable.
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found_${target})
    add_test(NAME Fuzz.${target}
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 SRSPLAN_FUZZ_SLOW_S=30
                     $<TARGET_FILE:srsplan_fuzz_${target}> -runs=${SRSPLAN_FUZZ_RUNS} -seed=1 -timeout=0
                     -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${target}_
                     ${found} ${srsplan_fuzz_seeds_${target}} ${srsplan_fuzz_dir}/regressions/${target})
    file(MAKE_DIRECTORY ${found})
  endif()
endforeach()
