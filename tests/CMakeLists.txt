# One GoogleTest executable per *_test.cpp (one test file per unit), registered with CTest.
include(GoogleTest)
file(GLOB SRSPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${SRSPLAN_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  # The constrained planner's tests: OMPL (through plan_bench) is linked before orocos-kdl.
  if(name MATCHES "^constrained_")
    target_link_libraries(${name} PRIVATE srsplan::plan_bench)
  endif()
  target_link_libraries(${name} PRIVATE srsplan_app_core GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SRSPLAN_BINARY="$<TARGET_FILE:srsplan>")
  srsplan_warnings(${name})
  # The scene tests reproduce FCL's faults with plain FCL and use it as an oracle.
  if(name MATCHES "^scene_")
    target_link_libraries(${name} PRIVATE fcl)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
