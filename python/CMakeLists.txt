# The Python package platoonsim (docs/python.md), built into BUILD/python/platoonsim: the
# compiled core (_core, pybind11) beside the package's Python files, for Debian's
# /usr/bin/python3 (where python3-numpy and python3-pytest are).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

set(PSIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(platoonsim_python NO_EXTRAS bindings/module.cpp bindings/readouts.cpp)
set_target_properties(platoonsim_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                                                   ${PSIM_PYTHON_DIR}/platoonsim)
target_link_libraries(platoonsim_python PRIVATE platoonsim_core)
file(GLOB_RECURSE PSIM_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/platoonsim/*.py)
foreach(f ${PSIM_PYTHON_FILES})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${f} ${PSIM_PYTHON_DIR}/${f} COPYONLY)
endforeach()

# (not under the sanitizers: python3 itself would need the sanitizer runtime preloaded)
if(PSIM_BUILD_TESTS AND NOT PSIM_SANITIZE)
  add_test(NAME Python.api COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.api PROPERTIES LABELS unit ENVIRONMENT
                       "PYTHONPATH=${PSIM_PYTHON_DIR};PSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR};PSIM_BINARY=$<TARGET_FILE:platoonsim>")
endif()
