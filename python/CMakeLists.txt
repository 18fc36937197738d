# The Python module `srsplan`: pybind11 bindings over the libraries (srsplan._core) and the pure-Python
# parts (run, sweeps), assembled in build/python/srsplan so that PYTHONPATH=build/python imports it.
#
# The interpreter is Debian's /usr/bin/python3 (the one python3-numpy, python3-distributed, ... install
# into), named explicitly: a python3 found first on PATH (pyenv, a venv) would build a module that
# neither imports Debian's numpy nor runs the tests.
set(SRSPLAN_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
set(Python_EXECUTABLE ${SRSPLAN_PYTHON_EXECUTABLE})
srsplan_require(Python python3-dev 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
srsplan_require(pybind11 pybind11-dev CONFIG)

# What the module and its tests import, each from Debian's archive.
foreach(pair numpy:python3-numpy yaml:python3-yaml tqdm:python3-tqdm distributed:python3-distributed
             pytest:python3-pytest)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 module)
  list(GET pair 1 debian)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import ${module}" RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "srsplan's Python module needs '${module}' in ${Python_EXECUTABLE}: install the Debian "
                        "package '${debian}' (tools/install_deps.sh installs everything).")
  endif()
endforeach()

set(SRSPLAN_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/srsplan)

# The module links our static libraries into a shared object: their code must be position independent
# (Debian's GCC compiles for PIE executables by default). The executables keep the default flags.
set_target_properties(srsplan_ik srsplan_scene srsplan_physics srsplan_planner srsplan_constrained srsplan_scenario
                      srsplan_bench srsplan_plan_bench PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(srsplan_python MODULE
  src/module.cpp
  src/model_bindings.cpp
  src/solver_bindings.cpp
  src/scene_bindings.cpp
  src/run_bindings.cpp
  src/solve_batch.cpp
  src/arrays.cpp
)
set_target_properties(srsplan_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SRSPLAN_PYTHON_PACKAGE_DIR})
target_include_directories(srsplan_python PRIVATE ${PROJECT_SOURCE_DIR})
# The libraries, never the program's glue (srsplan_app_core): the scenario library reads files and runs
# them, the report library writes report.html, bench the clearance experiment's parts.
target_link_libraries(srsplan_python PRIVATE srsplan_report srsplan::plan_bench srsplan::bench srsplan::scenario srsplan::ik srsplan::scene
                                             srsplan::planner Threads::Threads)
srsplan_warnings(srsplan_python)

# The pure-Python files next to the module (copied at build time, so an edit needs no re-configure).
set(SRSPLAN_PYTHON_FILES __init__.py _core.pyi py.typed sweep.py _sweep_file.py _cells.py _cluster.py bench_split.py)
set(copied)
foreach(f ${SRSPLAN_PYTHON_FILES})
  add_custom_command(OUTPUT ${SRSPLAN_PYTHON_PACKAGE_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/srsplan/${f} ${SRSPLAN_PYTHON_PACKAGE_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/srsplan/${f} VERBATIM)
  list(APPEND copied ${SRSPLAN_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(srsplan_python_files ALL DEPENDS ${copied})
add_dependencies(srsplan_python srsplan_python_files)

# `cmake --install`: into the interpreter's site-packages under the install prefix, relative to it so that
# `cmake --install build --prefix DIR` works too: lib/python3.X/dist-packages on Debian (its interpreter
# reads /usr/local/lib/python3.X/dist-packages), lib/python3.X/site-packages elsewhere.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; d = 'dist-packages' if 'posix_local' in sysconfig.get_scheme_names() else 'site-packages'; print('lib/python%d.%d/%s' % (*__import__('sys').version_info[:2], d))"
  OUTPUT_VARIABLE SRSPLAN_DEFAULT_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SRSPLAN_PYTHON_INSTALL_DIR ${SRSPLAN_DEFAULT_PYTHON_INSTALL_DIR} CACHE STRING
    "Where cmake --install puts the srsplan package (relative to the install prefix, or absolute)")
install(TARGETS srsplan_python LIBRARY DESTINATION ${SRSPLAN_PYTHON_INSTALL_DIR}/srsplan)
list(TRANSFORM SRSPLAN_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/srsplan/ OUTPUT_VARIABLE installed)
install(FILES ${installed} DESTINATION ${SRSPLAN_PYTHON_INSTALL_DIR}/srsplan)

if(SRSPLAN_BUILD_TESTS)
  # The test command builds what the tests run: the module comes with srsplan_tests.
  add_dependencies(srsplan_tests srsplan_python)
  file(GLOB SRSPLAN_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${SRSPLAN_PYTHON_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SRSPLAN_BINARY=$<TARGET_FILE:srsplan>;SRSPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
