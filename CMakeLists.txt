cmake_minimum_required(VERSION 3.16)
project(srsplan VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the benchmarks and the solve-time figures assume optimised code.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SRSPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SRSPLAN_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
# libFuzzer targets (tests/fuzz): needs clang, with -fsanitize=fuzzer-no-link (and the sanitizers) in
# CMAKE_CXX_FLAGS so that the libraries carry the coverage the fuzzer follows (tools/fuzz.sh configures it).
option(SRSPLAN_FUZZ "Link the fuzz targets with libFuzzer and run them under CTest (clang only)" OFF)
if(SRSPLAN_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SRSPLAN_FUZZ needs clang (libFuzzer): install the Debian packages 'clang-14' and "
                      "'libclang-rt-14-dev' and configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
option(SRSPLAN_BUILD_PYTHON "Build the Python module (python/: pybind11, Debian's /usr/bin/python3)" ON)

# Every dependency comes from Debian's archive; a missing one names its package.
macro(srsplan_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "srsplan needs ${pkg}: install the Debian package '${debian}' "
                        "(tools/install_deps.sh installs everything).")
  endif()
endmacro()

srsplan_require(Eigen3 libeigen3-dev)
srsplan_require(urdfdom liburdfdom-dev)
srsplan_require(urdfdom_headers liburdfdom-headers-dev)
srsplan_require(tinyxml2 libtinyxml2-dev)
srsplan_require(orocos_kdl liborocos-kdl-dev)
# kdl_parser's CMake config drags in ROS's build tooling; its header and library are all we need.
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(KDL_PARSER_LIBRARY kdl_parser)
if(NOT KDL_PARSER_INCLUDE_DIR OR NOT KDL_PARSER_LIBRARY)
  message(FATAL_ERROR "srsplan needs kdl_parser: install the Debian package 'libkdl-parser-dev' "
                      "(tools/install_deps.sh installs everything).")
endif()
srsplan_require(NLopt libnlopt-cxx-dev)
srsplan_require(assimp libassimp-dev)
srsplan_require(nlohmann_json nlohmann-json3-dev)
srsplan_require(CLI11 libcli11-dev)
srsplan_require(yaml-cpp libyaml-cpp-dev)
srsplan_require(Threads libc6-dev)
# FCL 0.7's CMake config brings the imported target `fcl` and finds its own dependencies, libccd
# (libccd-dev) and octomap (liboctomap-dev), which Debian installs with libfcl-dev.
srsplan_require(fcl libfcl-dev)
# Qhull (reentrant C library) for convex hulls.
srsplan_require(Qhull libqhull-dev)

# Warnings on our own targets only (never global flags).
function(srsplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

add_subdirectory(ik)
add_subdirectory(scene)
add_subdirectory(planner/constrained)
add_subdirectory(planner)
add_subdirectory(planner/scenario)
add_subdirectory(bench)
add_subdirectory(app)

if(SRSPLAN_BUILD_TESTS)
  enable_testing()
  srsplan_require(GTest libgtest-dev)
  add_subdirectory(tests)
endif()

# After the tests: the module's pytest suite is registered with CTest too.
if(SRSPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
