# The srsplan command-line program: thin glue over the libraries.

# The HTML report inlines three.js (Debian's libjs-three: the classic build and the examples/js orbit
# controls) and its own viewer, turned into a C++ source at build time so report.html opens offline.
find_file(SRSPLAN_THREE_JS three.min.js PATHS /usr/share/javascript/three/build NO_DEFAULT_PATH)
find_file(SRSPLAN_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH)
if(NOT SRSPLAN_THREE_JS OR NOT SRSPLAN_ORBIT_CONTROLS_JS)
  message(FATAL_ERROR "three.js not found under /usr/share/javascript/three: install the Debian package libjs-three")
endif()
set(SRSPLAN_REPORT_ASSETS
    kThreeJs=${SRSPLAN_THREE_JS}
    kOrbitControlsJs=${SRSPLAN_ORBIT_CONTROLS_JS}
    kViewerJs=${CMAKE_CURRENT_SOURCE_DIR}/report/viewer.js
    kStyleCss=${CMAKE_CURRENT_SOURCE_DIR}/report/report.css)
set(SRSPLAN_REPORT_ASSET_FILES ${SRSPLAN_REPORT_ASSETS})
list(TRANSFORM SRSPLAN_REPORT_ASSET_FILES REPLACE "^[A-Za-z]+=" "")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
          "-DASSETS=${SRSPLAN_REPORT_ASSETS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/report/embed_assets.cmake
  DEPENDS ${SRSPLAN_REPORT_ASSET_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/report/embed_assets.cmake
  COMMENT "Embedding three.js and the report viewer"
  VERBATIM)
# The offline report (report.html): its own library, so the Python module writes the same folder as
# `srsplan run` without linking the program's glue.
add_library(srsplan_report STATIC base64.cpp report.cpp ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp)
target_compile_features(srsplan_report PUBLIC cxx_std_17)
target_include_directories(srsplan_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(srsplan_report PUBLIC srsplan::scenario srsplan::ik srsplan::scene srsplan::planner
                                            nlohmann_json::nlohmann_json)
set_target_properties(srsplan_report PROPERTIES POSITION_INDEPENDENT_CODE ON)
srsplan_warnings(srsplan_report)

add_library(srsplan_app_core STATIC
  bench_ik_command.cpp
  bench_clearance_command.cpp
  interrupt.cpp
  run_command.cpp
  model_command.cpp
  bench_plan_command.cpp
)
target_compile_features(srsplan_app_core PUBLIC cxx_std_17)
target_include_directories(srsplan_app_core PUBLIC ${PROJECT_SOURCE_DIR})
# plan_bench (OMPL) first: OMPL is linked before orocos-kdl.
target_link_libraries(srsplan_app_core PUBLIC srsplan_report srsplan::plan_bench srsplan::scenario srsplan::ik srsplan::scene srsplan::planner
                                              srsplan::bench nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(srsplan_app_core PUBLIC SRSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srsplan_warnings(srsplan_app_core)

add_executable(srsplan main.cpp)
target_link_libraries(srsplan PRIVATE srsplan_app_core)
srsplan_warnings(srsplan)
# three.min.js is one literal of about 850 kB: GCC and Clang take it; -Wpedantic would warn past 64 kB.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
