cmake_minimum_required(VERSION 3.18)
project(monotower VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Stage libraries are shared objects: the build tree finds them by RPATH, an installed binary in ../lib.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# Every dependency is a Debian package (see README and tools/setup.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt 9 REQUIRED)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode ida)
find_package(HDF5 REQUIRED COMPONENTS C CXX HL)  # HL: dimension scales (Capytaine NetCDF-4 export)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

# -DMONOTOWER_SANITIZE=ON (CMake preset `asan`, build-asan/): AddressSanitizer and UBSan on everything.
option(MONOTOWER_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(MONOTOWER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The stage libraries and the executable (src/CMakeLists.txt lists each stage's allowed dependencies).
add_subdirectory(src)

# Tests (and Catch2) only with BUILD_TESTING (ON by default; include(CTest) defines it).
include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2.13 REQUIRED)
  add_subdirectory(tests)
endif()

# The manual (docs/): target `docs` and the CTests labelled `docs`.
add_subdirectory(docs)

# `cmake --install build --prefix DIR`: DIR/bin/monotower, the stage libraries in DIR/lib (RPATH
# $ORIGIN/../lib), the tools and the shipped models and scenarios in DIR/share/monotower (the scenarios
# name their models by relative path, ../models/, which the layout keeps).
include(GNUInstallDirs)
get_property(monotower_layers GLOBAL PROPERTY MONOTOWER_LAYERS)
set(monotower_stage_targets "")
foreach(layer ${monotower_layers})
  string(REGEX REPLACE ":.*" "" stage "${layer}")
  list(APPEND monotower_stage_targets mt_${stage})
endforeach()
install(TARGETS monotower ${monotower_stage_targets}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION lib)  # lib, not a multiarch LIBDIR: the RPATH above is $ORIGIN/../lib
file(GLOB monotower_tools ${CMAKE_SOURCE_DIR}/tools/*.py ${CMAKE_SOURCE_DIR}/tools/*.sh)
install(PROGRAMS ${monotower_tools} DESTINATION ${CMAKE_INSTALL_DATADIR}/monotower/tools)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/models ${CMAKE_SOURCE_DIR}/scenarios
        DESTINATION ${CMAKE_INSTALL_DATADIR}/monotower FILES_MATCHING PATTERN "*.toml")
