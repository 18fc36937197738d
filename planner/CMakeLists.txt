# planner: repetitive Cartesian tasks (paper Section 3), solving them point by point with any IK solver,
# the figures of the result, and the run pipeline with its steps (path, scene, q0 search, solve, plan,
# clearance, simulation). Uses ik, scene, scene/physics and planner/constrained; no file formats.
add_library(srsplan_planner
  cartesian_task.cpp
  path_runner.cpp
  path_metrics.cpp
  reach_check.cpp
  value_range.cpp
  heap_optional.cpp
  run_spec.cpp
  run_results.cpp
  path_steps.cpp
  run_pipeline.cpp
  scene_steps.cpp
  plan_step.cpp
  q0_search.cpp
  random_scene.cpp
  screw_sequence.cpp
  simulation_step.cpp
)
add_library(srsplan::planner ALIAS srsplan_planner)
target_compile_features(srsplan_planner PUBLIC cxx_std_17)
target_include_directories(srsplan_planner PUBLIC ${PROJECT_SOURCE_DIR})
# The constrained planner (OMPL) first: OMPL is linked before orocos-kdl.
target_link_libraries(srsplan_planner PUBLIC srsplan::constrained srsplan::ik srsplan::scene srsplan::physics)
srsplan_warnings(srsplan_planner)
