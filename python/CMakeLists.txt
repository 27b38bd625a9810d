# The Python module `discoverage` (a package holding the pybind11 extension `_discoverage`).
# Built only when pybind11, the Python headers and NumPy are found; otherwise skipped with a note.
#
# Debian's /usr/bin/python3 is the interpreter the Debian packages (python3-numpy, python3-pytest)
# belong to; another python3 first on PATH (pyenv, a venv without them) would lose NumPy, so it is
# the default when present. Pass -DPython3_EXECUTABLE=... to choose another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the Python module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)  # uses the Python3 found above (pybind11's FindPython mode)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "discoverage: Python module skipped (needs pybind11-dev, python3-dev, python3-numpy)")
  return()
endif()
message(STATUS "discoverage: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

# The extension is a shared object: the static layers it links must be position independent.
foreach(layer core explore control sim study maps io)
  set_target_properties(discoverage_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

# The package directory in the build tree: PYTHONPATH=<build>/python imports it as installed.
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/discoverage)
pybind11_add_module(_discoverage
  src/module.cpp
  src/maps.cpp
  src/scenario.cpp
  src/simulation.cpp
  src/strategies.cpp
  src/controller.cpp
  src/batch.cpp)
target_link_libraries(_discoverage PRIVATE discoverage::io discoverage_warnings)
target_compile_definitions(_discoverage PRIVATE DISCOVERAGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
set_target_properties(_discoverage PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(discoverage/${file} ${package_dir}/${file} COPYONLY)
endforeach()

if(DISCOVERAGE_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(STATUS "discoverage: Python tests skipped (needs python3-pytest)")
  else()
    add_test(NAME python_tests
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_tests PROPERTIES
      TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};DISCOVERAGE_CLI=$<TARGET_FILE:discoverage>;DISCOVERAGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};DISCOVERAGE_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  endif()
  # Memory check of views outliving their simulation, where valgrind is installed: the asan and
  # clang presets build no Python module (CI builds it once, in release).
  find_program(DISCOVERAGE_VALGRIND valgrind)
  if(DISCOVERAGE_VALGRIND)
    add_test(NAME python_views_memcheck
             COMMAND ${DISCOVERAGE_VALGRIND} --error-exitcode=9 --leak-check=no -q
                     ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/lifetime_check.py)
    set_tests_properties(python_views_memcheck PROPERTIES
      TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONMALLOC=malloc;DISCOVERAGE_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  endif()
endif()
