# planner/scenario: scenario files (YAML, the one field table) into a validated planner::RunSpec, and the
# results folder (CSV, metrics.json, the plot script) written from planner::RunResults. yaml-cpp stays
# inside this library's .cpp files. The library below bench/ and app/ (and the Python bindings) that
# reads a scenario and writes its results.
add_library(srsplan_scenario
  atomic_file.cpp
  machine_info.cpp
  robot_args.cpp
  srs_report.cpp
  yaml_reader.cpp
  joint_fields.cpp
  solvers_section.cpp
  task_section.cpp
  plan_section.cpp
  scene_section.cpp
  simulate_section.cpp
  scenario_loader.cpp
  scenario_reference.cpp
  scenario_run.cpp
  results_marker.cpp
  staged_directory.cpp
  run_inputs.cpp
  results_writer.cpp
  srs_approximation.cpp
  gnuplot_plots.cpp
)
add_library(srsplan::scenario ALIAS srsplan_scenario)
target_compile_features(srsplan_scenario PUBLIC cxx_std_17)
target_include_directories(srsplan_scenario PUBLIC ${PROJECT_SOURCE_DIR})
# The constrained planner (OMPL) first: OMPL is linked before orocos-kdl.
target_link_libraries(srsplan_scenario PUBLIC srsplan::constrained srsplan::planner nlohmann_json::nlohmann_json
                                       PRIVATE yaml-cpp)
# The bundled robot, gripper and bolt are found under the source folder (RobotArgs' default URDF).
target_compile_definitions(srsplan_scenario PUBLIC SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            PRIVATE SRSPLAN_VERSION="${PROJECT_VERSION}")
srsplan_warnings(srsplan_scenario)
