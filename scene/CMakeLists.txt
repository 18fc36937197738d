# scene: robot and obstacle geometry, collision and clearance queries. Uses ik; assimp stays inside
# mesh_loader.cpp, Qhull inside convex_hull.cpp, FCL inside the collision world's .cpp files.
add_library(srsplan_scene
  mesh_loader.cpp
  obstacle.cpp
  shape_tessellation.cpp
  convex_hull.cpp
  capsule.cpp
  primitive_distance.cpp
  query_timing.cpp
  robot_geometry.cpp
  self_collision.cpp
  fcl_narrowphase.cpp
  collision_world.cpp
  motion_check.cpp
  trajectory_clearance.cpp
)
add_library(srsplan::scene ALIAS srsplan_scene)
target_compile_features(srsplan_scene PUBLIC cxx_std_17)
target_link_libraries(srsplan_scene PUBLIC srsplan::ik PRIVATE assimp::assimp Qhull::qhull_r fcl)
srsplan_warnings(srsplan_scene)
