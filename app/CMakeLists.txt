# The srsplan command-line program: thin glue over the libraries.
add_library(srsplan_app_core STATIC
  atomic_file.cpp
  machine_info.cpp
  bench_ik_command.cpp
  bench_clearance_command.cpp
  robot_args.cpp
  yaml_reader.cpp
  scenario_loader.cpp
  staged_directory.cpp
  run_results.cpp
  gnuplot_plots.cpp
  run_command.cpp
  model_command.cpp
  plan_command.cpp
)
target_compile_features(srsplan_app_core PUBLIC cxx_std_17)
target_include_directories(srsplan_app_core PUBLIC ${PROJECT_SOURCE_DIR})
# plan_bench (OMPL) first: OMPL is linked before orocos-kdl.
target_link_libraries(srsplan_app_core PUBLIC srsplan::plan_bench srsplan::ik srsplan::scene srsplan::planner srsplan::bench
                                              nlohmann_json::nlohmann_json CLI11::CLI11
                                       PRIVATE yaml-cpp)
target_compile_definitions(srsplan_app_core PUBLIC SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srsplan_warnings(srsplan_app_core)

add_executable(srsplan main.cpp)
target_link_libraries(srsplan PRIVATE srsplan_app_core)
srsplan_warnings(srsplan)
