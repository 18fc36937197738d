# The benchmark experiments: IK (`srsplan bench ik`) and clearance in random scenes (`srsplan bench
# clearance`), each on the libraries' own request types (the clearance benchmark on a validated RunSpec),
# and the Google Benchmark micro-benchmarks. bench/ uses planner/ and planner/scenario, never app/.
add_library(srsplan_bench ik_benchmark.cpp clearance_benchmark.cpp clearance_experiment.cpp)
add_library(srsplan::bench ALIAS srsplan_bench)
target_compile_features(srsplan_bench PUBLIC cxx_std_17)
# The scenario library for the clearance experiment of a file (and its parts, merged).
target_link_libraries(srsplan_bench PUBLIC srsplan::scenario srsplan::planner srsplan::ik nlohmann_json::nlohmann_json)
srsplan_warnings(srsplan_bench)

# The constrained planning experiment on a plan run's validated spec (srsplan_plan_benchmark and
# `srsplan bench plan`), its report writers (tables, runs, JSON, OMPL's log, box plots) and the chart IK
# benchmark.
add_library(srsplan_plan_bench plan_benchmark.cpp plan_benchmark_report.cpp plan_experiment.cpp chart_ik_benchmark.cpp)
add_library(srsplan::plan_bench ALIAS srsplan_plan_bench)
target_compile_features(srsplan_plan_bench PUBLIC cxx_std_17)
target_link_libraries(srsplan_plan_bench PUBLIC srsplan::scenario srsplan::constrained srsplan::planner PRIVATE nlohmann_json::nlohmann_json)
srsplan_warnings(srsplan_plan_bench)
add_executable(srsplan_plan_benchmark plan_benchmark_main.cpp)
target_link_libraries(srsplan_plan_benchmark PRIVATE srsplan::plan_bench srsplan::scenario)
target_compile_definitions(srsplan_plan_benchmark PRIVATE SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srsplan_warnings(srsplan_plan_benchmark)

if(SRSPLAN_BUILD_BENCHMARKS)
  srsplan_require(benchmark libbenchmark-dev)
  add_executable(srsplan_micro_benchmarks micro_benchmarks.cpp)
  target_link_libraries(srsplan_micro_benchmarks PRIVATE srsplan::ik benchmark::benchmark)
  target_compile_definitions(srsplan_micro_benchmarks PRIVATE SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  srsplan_warnings(srsplan_micro_benchmarks)

  # Scene query timing (a plain timing program; FCL also directly, for the plain-FCL comparison).
  add_executable(srsplan_scene_benchmark scene_benchmark.cpp)
  target_link_libraries(srsplan_scene_benchmark PRIVATE srsplan::scene fcl)
  target_compile_definitions(srsplan_scene_benchmark PRIVATE SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  srsplan_warnings(srsplan_scene_benchmark)
endif()

# The physics check of the screw scenario per solver and constraint solver, the step cost against a plain
# Bullet arm + gripper (plain_bullet_arm.cpp uses Bullet directly, for that comparison), and the thread and
# pad experiments of each option (--study).
find_package(PkgConfig QUIET)
pkg_check_modules(BENCH_BULLET_F64 REQUIRED IMPORTED_TARGET bullet-float64)
add_executable(srsplan_physics_benchmark physics_benchmark.cpp physics_study.cpp plain_bullet_arm.cpp)
target_link_libraries(srsplan_physics_benchmark PRIVATE srsplan::scenario srsplan::planner srsplan::physics
                      PkgConfig::BENCH_BULLET_F64)
target_compile_definitions(srsplan_physics_benchmark PRIVATE SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srsplan_warnings(srsplan_physics_benchmark)

