# The Python module `monotower` (issue 21): src/python/monotower/ (the package) and _core (pybind11, the C++
# below it). MONOTOWER_PYTHON = AUTO (default: built when Debian's pybind11-dev and python3-dev are
# found), ON (required) or OFF. The build tree holds the package in build/python/monotower
# (PYTHONPATH=build/python); `cmake --install` puts it into <prefix>/lib/python3.X/dist-packages, where
# Debian's /usr/bin/python3 looks for a prefix of /usr/local (and /usr).
set(MONOTOWER_PYTHON AUTO CACHE STRING "build the Python module monotower: AUTO, ON or OFF")
set_property(CACHE MONOTOWER_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(MONOTOWER_PYTHON STREQUAL "OFF")
  message(STATUS "monotower: Python module off (MONOTOWER_PYTHON=OFF)")
  return()
endif()
# Debian's interpreter, not another python3 first on PATH (toolchain.md): the module is built for it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(MONOTOWER_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "monotower: MONOTOWER_PYTHON=ON needs python3-dev and pybind11-dev (tools/setup.sh)")
  endif()
  message(STATUS "monotower: pybind11 or python3-dev not found: no Python module")
  return()
endif()
message(STATUS "monotower: Python module for ${Python3_EXECUTABLE} ${Python3_VERSION} (pybind11 ${pybind11_VERSION})")

set(MONOTOWER_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/monotower)
set(MONOTOWER_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the package monotower, relative to the prefix")
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(monotower_python MODULE NO_EXTRAS ${python_sources})  # NO_EXTRAS: no LTO (slow links on 2 cores)
target_link_libraries(monotower_python PRIVATE monotower_core hdf5::hdf5)
target_include_directories(monotower_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# <prefix>/lib/python3.X/dist-packages/monotower/_core.so finds the stage libraries in <prefix>/lib.
set_target_properties(monotower_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${MONOTOWER_PYTHON_PACKAGE}
                      INSTALL_RPATH "$ORIGIN/../../..")
file(GLOB python_package CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/monotower/*.py)
foreach(py ${python_package})
  get_filename_component(name ${py} NAME)
  configure_file(${py} ${MONOTOWER_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()
install(TARGETS monotower_python LIBRARY DESTINATION ${MONOTOWER_PYTHON_INSTALL_DIR}/monotower)
install(FILES ${python_package} DESTINATION ${MONOTOWER_PYTHON_INSTALL_DIR}/monotower)
