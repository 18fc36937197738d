# The GoogleTest suite: one test file per unit (tests/*_test.cpp), linked into one executable so the
# suite links once (CI's time goes to compiling, not to linking thirty copies of FCL and assimp), and
# every test registered with CTest on its own so `ctest -j` runs them in parallel.
include(GoogleTest)
srsplan_require(PNG libpng-dev)  # the report's browser test reads chromium's screenshots
file(GLOB SRSPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(srsplan_tests ${SRSPLAN_TEST_SOURCES} test_support.cpp plan_fixtures.cpp clearance_oracle.cpp)
# Compile cost, CI's largest (docs/running.md, "Build and test time"): each test file alone spent 10-16 s of
# CPU at -O3, much of it parsing the same Eigen, GoogleTest, FCL and standard headers again. A unity build compiles
# the test files SRSPLAN_TEST_UNITY_BATCH at a time as one translation unit each (1 or 0: one per file, for
# editing one test). Every test file keeps its helpers in an anonymous namespace under names of its own.
set(SRSPLAN_TEST_UNITY_BATCH 8 CACHE STRING "Test files compiled together as one unit (1: each alone)")
if(SRSPLAN_TEST_UNITY_BATCH GREATER 1)
  set_target_properties(srsplan_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SRSPLAN_TEST_UNITY_BATCH})
  # The program's replacement operator new and delete (malloc and free) stay in a unit of their own: GCC,
  # seeing them inlined beside the tests' new-expressions, warned of a mismatched free at each of them.
  set_source_files_properties(test_support.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
# The scene tests reproduce FCL's faults with plain FCL and use it as an oracle. The physics tests drive
# the Bullet world through its library (no Bullet type in a test). The constrained planner's (plan_bench,
# OMPL) comes first so OMPL is linked before orocos-kdl.
target_link_libraries(srsplan_tests PRIVATE srsplan::plan_bench srsplan_app_core srsplan_physics fcl GTest::gtest_main
                                            GTest::gmock)
target_compile_definitions(srsplan_tests PRIVATE SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 SRSPLAN_BINARY="$<TARGET_FILE:srsplan>")
srsplan_warnings(srsplan_tests)
# The test code itself at -O1 in Release (the libraries it tests stay -O3): the tests' own code (fixtures,
# oracles) is not where their time goes, and -O1 compiles it in less CPU time (docs/running.md).
target_compile_options(srsplan_tests PRIVATE $<$<CONFIG:Release>:-O1>)
# Options for the test code only, after the ones above (a ;-list; the sanitized build: no fuzzer coverage).
set(SRSPLAN_TEST_CXX_OPTIONS "" CACHE STRING "Extra compile options of the test code (srsplan_tests) only")
target_compile_options(srsplan_tests PRIVATE ${SRSPLAN_TEST_CXX_OPTIONS})
# The report's browser test decodes chromium's screenshots with libpng and keeps them in the build folder.
target_link_libraries(srsplan_tests PRIVATE PNG::PNG)
# The scenario mutation test reads and writes YAML itself (the mutants).
target_link_libraries(srsplan_tests PRIVATE yaml-cpp)
target_compile_definitions(srsplan_tests PRIVATE SRSPLAN_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test_outputs")
# The CLI tests run the srsplan binary and the bench programs (their arguments, not their timings).
add_dependencies(srsplan_tests srsplan srsplan_physics_benchmark srsplan_plan_benchmark)
target_compile_definitions(srsplan_tests PRIVATE SRSPLAN_PHYSICS_BENCHMARK="$<TARGET_FILE:srsplan_physics_benchmark>"
                                                 SRSPLAN_PLAN_BENCHMARK="$<TARGET_FILE:srsplan_plan_benchmark>")
if(TARGET srsplan_scene_benchmark)
  add_dependencies(srsplan_tests srsplan_scene_benchmark)
  target_compile_definitions(srsplan_tests PRIVATE SRSPLAN_SCENE_BENCHMARK="$<TARGET_FILE:srsplan_scene_benchmark>")
endif()
gtest_discover_tests(srsplan_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
# Dependencies point one way (tools/check_layering.cmake): an #include or a link of ours that points up
# the layering fails this test.
add_test(NAME Layering.IncludesAndLinksPointDown
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/tools/check_layering.cmake)

# The fuzz targets, their corpus replays and (SRSPLAN_FUZZ=ON) their bounded libFuzzer runs.
add_subdirectory(fuzz)
