# planner: repetitive Cartesian tasks (paper Section 3), solving them point by point with any IK solver,
# the figures of the result, and the run pipeline with its scene steps. Uses ik and scene; no file formats.
add_library(srsplan_planner
  cartesian_task.cpp
  path_runner.cpp
  path_metrics.cpp
  reach_check.cpp
  run_pipeline.cpp
  scene_steps.cpp
  q0_search.cpp
  random_scene.cpp
  screw_sequence.cpp
  simulation_step.cpp
)
add_library(srsplan::planner ALIAS srsplan_planner)
target_compile_features(srsplan_planner PUBLIC cxx_std_17)
target_include_directories(srsplan_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(srsplan_planner PUBLIC srsplan::ik srsplan::scene srsplan::physics)
srsplan_warnings(srsplan_planner)
