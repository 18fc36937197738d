# scene/physics: the Bullet multibody world (issue 11). Bullet (double precision, pkg-config
# bullet-float64, Debian's libbullet-dev) stays inside physics_world.cpp; urdfdom inside part_model.cpp.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(BULLET_F64 QUIET IMPORTED_TARGET bullet-float64)
endif()
if(NOT BULLET_F64_FOUND)
  message(FATAL_ERROR "srsplan needs Bullet in double precision (pkg-config bullet-float64): install the Debian "
                      "package 'libbullet-dev' (tools/install_deps.sh installs everything).")
endif()
add_library(srsplan_physics
  part_model.cpp
  physics_world.cpp
)
add_library(srsplan::physics ALIAS srsplan_physics)
target_compile_features(srsplan_physics PUBLIC cxx_std_17)
target_include_directories(srsplan_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(srsplan_physics PUBLIC srsplan::scene srsplan::ik PRIVATE PkgConfig::BULLET_F64 ${urdfdom_LIBRARIES})
target_include_directories(srsplan_physics SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
srsplan_warnings(srsplan_physics)
