# planner/constrained: Cartesian-constrained planning with OMPL, the SRS IK as projection and sampler.
# OMPL stays inside constrained_planner.cpp. OMPL is linked before orocos-kdl (which srsplan::ik brings):
# the other order lets KDL's copy of an Eigen JacobiSVD weak symbol win and breaks OMPL's Newton at run time.
srsplan_require(ompl libompl-dev)
add_library(srsplan_constrained
  tool_constraint.cpp
  srs_projection.cpp
  constrained_planner.cpp
  plan_path_check.cpp
  srs_chart.cpp
  srs_chart_space.cpp
  plan_task.cpp
)
add_library(srsplan::constrained ALIAS srsplan_constrained)
target_compile_features(srsplan_constrained PUBLIC cxx_std_17)
target_include_directories(srsplan_constrained PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(srsplan_constrained SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(srsplan_constrained PUBLIC ${OMPL_LIBRARIES} srsplan::scene srsplan::ik)
srsplan_warnings(srsplan_constrained)
