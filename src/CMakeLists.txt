# One library per stage (target mt_<stage>), in data-flow order. Each stage links only the stages it may use (its allowed
# dependencies, listed here); everything after it in this file is forbidden to it. The libraries are
# shared objects linked with -Wl,--no-undefined, so a call from a stage into one it does not list fails
# to link; tools/check_layering.py (CTest `layering`) also rejects an #include of a stage not listed,
# which catches header-only back-edges too.
#
#   stage        allowed dependencies (besides external packages)
#   core         -                       numerics and types every stage uses: pi, errors, quadrature, threads
#   model        core                    TOML -> checked Model
#   geometry     model                   R_e, R_i, section properties, N(z)
#   basis        geometry                the functional basis (59)-(62), or elements split at its breakpoints
#   sloshing     geometry                natural sloshing modes (63)
#   hydro        basis sloshing          strip and Trefftz constraints, heave radiation
#   structure    basis geometry          M_A, M_B, soil springs
#   eigen        hydro structure         (57), (58), (40)
#   loads        basis geometry structure   section loads: soil reactions, E I W''
#   response     eigen loads             frequency-domain wave response (rao)
#   scenario     model                   a simulation run's settings
#   ground       scenario                ground-motion records (AT2, CSV, HDF5) and their response spectra
#   waves        hydro scenario          wave spectra, components, elevation records, force synthesis
#   timedomain   core                    kernels, convolution, state-space fit, CVODE/IDA (no tower physics)
#   statespace   eigen scenario timedomain waves ground   the truncated modal ODE (+ the wave and ground input)
#   exchange     eigen timedomain        the database in the DOFs of WAMIT/BEMIO/Capytaine files (rigid 6 +
#                                        generalised modes, K(t)), the foreign tables and the comparison (issue 22)
#   output       statespace exchange     HDF5/CSV/JSON writers (write, never compute)
#   spectral     output                  FFT, matrix pencil, verify
#   run          spectral response       the pipelines of one run (eigen report, rao, simulate + verify) as
#                                        functions from checked inputs to results in memory; writing the
#                                        files is a separate step (cli, campaign and the Python module call it)
#   campaign     run                     samples of a campaign file through eigen or simulate + verify;
#                                        MPI (optional) only in campaign/Transport.cpp
#   cli          everything              the executable
#   python       everything but cli      the Python module monotower (src/python/CMakeLists.txt; optional)
function(monotower_stage name)
  cmake_parse_arguments(ARG "" "" "STAGES;PACKAGES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(mt_${name} SHARED ${sources})
  target_include_directories(mt_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(mt_${name} PUBLIC cxx_std_17)
  target_link_options(mt_${name} PRIVATE -Wl,--no-undefined)
  set(stage_targets "")
  foreach(dep ${ARG_STAGES})
    list(APPEND stage_targets mt_${dep})
  endforeach()
  target_link_libraries(mt_${name} PUBLIC ${stage_targets} ${ARG_PACKAGES})
  string(REPLACE ";" "," deps_text "${ARG_STAGES}")
  set_property(GLOBAL APPEND PROPERTY MONOTOWER_LAYERS "${name}:${deps_text}")
endfunction()

monotower_stage(core PACKAGES Eigen3::Eigen Threads::Threads)
monotower_stage(model STAGES core PACKAGES tomlplusplus::tomlplusplus fmt::fmt)
monotower_stage(geometry STAGES model)
monotower_stage(basis STAGES geometry)
monotower_stage(sloshing STAGES geometry)
monotower_stage(hydro STAGES basis sloshing)
monotower_stage(structure STAGES basis geometry)
monotower_stage(eigen STAGES hydro structure)
monotower_stage(loads STAGES basis geometry structure)
monotower_stage(response STAGES eigen loads)
monotower_stage(scenario STAGES model)
monotower_stage(ground STAGES scenario PACKAGES hdf5::hdf5_cpp hdf5::hdf5)
monotower_stage(waves STAGES hydro scenario PACKAGES PkgConfig::FFTW3 hdf5::hdf5_cpp hdf5::hdf5)
monotower_stage(timedomain STAGES core PACKAGES SUNDIALS::cvode SUNDIALS::ida fmt::fmt)
monotower_stage(statespace STAGES eigen loads scenario timedomain waves ground PACKAGES PkgConfig::FFTW3)
monotower_stage(exchange STAGES eigen timedomain)
monotower_stage(output STAGES statespace exchange PACKAGES hdf5::hdf5_cpp hdf5::hdf5 hdf5::hdf5_hl)
monotower_stage(spectral STAGES output PACKAGES PkgConfig::FFTW3)
monotower_stage(run STAGES spectral response)
monotower_stage(campaign STAGES run)
# MPI is optional (campaign runs share samples among ranks); Debian's OpenMPI comes with libsundials-dev.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(mt_campaign PRIVATE MPI::MPI_CXX)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/campaign/Transport.cpp PROPERTIES
    COMPILE_DEFINITIONS MONOTOWER_HAVE_MPI=1)
  message(STATUS "monotower: MPI found: campaign runs share samples under mpirun")
else()
  message(STATUS "monotower: MPI not found: campaigns run in one process")
endif()
target_compile_definitions(mt_core PUBLIC MONOTOWER_VERSION="${PROJECT_VERSION}")

# Everything the executable and the tests link.
add_library(monotower_core INTERFACE)
target_link_libraries(monotower_core INTERFACE mt_campaign mt_response mt_ground)

# The allowed dependencies, for tools/check_layering.py.
get_property(layers GLOBAL PROPERTY MONOTOWER_LAYERS)
string(REPLACE ";" "\n" layers_text "${layers}")
# The Python module is a front end like cli (not a stage library) that may use every stage but cli.
file(WRITE ${CMAKE_BINARY_DIR}/layers.txt "${layers_text}\npython:campaign\n")

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(monotower ${cli_sources})
target_link_libraries(monotower PRIVATE monotower_core CLI11::CLI11)
# The executable lives at build/monotower (README's commands use that path).
set_target_properties(monotower PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The Python module (MONOTOWER_PYTHON=AUTO|ON|OFF).
add_subdirectory(python)
