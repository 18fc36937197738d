# One GoogleTest executable per *_test.cpp (one test file per unit), registered with CTest.
include(GoogleTest)
srsplan_require(PNG libpng-dev)  # the report's browser test reads chromium's screenshots
file(GLOB SRSPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${SRSPLAN_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE srsplan_app_core GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SRSPLAN_BINARY="$<TARGET_FILE:srsplan>")
  srsplan_warnings(${name})
  # The scene tests reproduce FCL's faults with plain FCL and use it as an oracle.
  if(name MATCHES "^scene_")
    target_link_libraries(${name} PRIVATE fcl)
  endif()
  # The browser test decodes chromium's screenshot with libpng and keeps it in the build folder.
  if(name STREQUAL "report_browser_test")
    target_link_libraries(${name} PRIVATE PNG::PNG)
    target_compile_definitions(${name} PRIVATE SRSPLAN_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test_outputs")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
