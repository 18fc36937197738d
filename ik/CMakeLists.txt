# ik: robot model, kinematics and IK solvers. Depends on nothing of ours.
add_library(srsplan_ik
  robot_model.cpp
  robot_model_urdf.cpp
  urdf_internal.cpp
  package_path.cpp
  kinematics.cpp
  srs_structure.cpp
  ik_solver.cpp
  joint_sampling.cpp
  statistics.cpp
  kdl_chain.cpp
  kdl_solver.cpp
  srs_map_h.cpp
  srs_map_g.cpp
  srs_coupled_sum.cpp
  srs_refine.cpp
  srs_solver.cpp
  solver_registry.cpp
  trac_ik_solver.cpp
)
add_library(srsplan::ik ALIAS srsplan_ik)
target_include_directories(srsplan_ik PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(srsplan_ik PUBLIC cxx_std_17)
target_link_libraries(srsplan_ik
  PUBLIC Eigen3::Eigen
  PRIVATE ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 ${orocos_kdl_LIBRARIES} ${KDL_PARSER_LIBRARY} NLopt::nlopt
          Threads::Threads)
target_include_directories(srsplan_ik SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS} ${KDL_PARSER_INCLUDE_DIR})
srsplan_warnings(srsplan_ik)
