cmake_minimum_required(VERSION 3.25)
project(base_roughness_dem VERSION 0.1.0 LANGUAGES CXX)

# Granular chute-flow simulator and base-roughness indicator R_a
# (Jing, Kwok, Leung & Sobral). One core templated on the space dimension,
# instantiated for discs (dem2d) and spheres (dem3d).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEM_BUILD_TESTS "Build the unit tests" ON)
option(DEM_BUILD_BENCH "Build the benchmarks" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer for every target (.ci/run
# runs the unit tests once more in such a build, build-sanitize/).
option(DEM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(DEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets of the readers (fuzz/; clang, with the sanitizers; dev/fuzz.sh).
option(DEM_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(DEM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies: Debian 12 packages only ------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenMP REQUIRED)
# VTK's XML writers and readers: ParaView output of bases (core/io only).
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML IOLegacy)
# zlib: gzip-compressed particle files (LAMMPS dumps .gz).
find_package(ZLIB REQUIRED)

# An OpenMP pragma in a file built without OpenMP is an error, not a silent
# single thread (a layer library must link OpenMP to use it).
set(DEM_WARNINGS -Wall -Wextra -Wpedantic -Werror=unknown-pragmas)
include(GNUInstallDirs)
# Data files (slip thresholds, presets, example bases): installed under
# <prefix>/share/base_roughness_dem, found there from the installed programs
# (relative to their own location) and from the installed Python module; the
# source tree's data/ serves the build tree (core/common/data_directory.hpp).
set(DEM_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(DEM_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/${PROJECT_NAME}")
file(RELATIVE_PATH DEM_DATA_RELATIVE "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${DEM_INSTALL_DATADIR}")
file(RELATIVE_PATH DEM_DATA_RELATIVE_TO_LIB "/prefix/${CMAKE_INSTALL_LIBDIR}" "/prefix/${DEM_INSTALL_DATADIR}")
# Every library is position-independent: the shared library that is
# installed and the Python module are made of the same objects.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# --- Libraries ----------------------------------------------------------------
# One library per folder of core/, each linking only the layers below it
# (common, geometry < engine < roughness < bases < io < chute; the README's
# Layout); an include that runs back up fails `ctest -R layering`. dem_dim2 / dem_dim3 hold
# only what differs between the dimensions (explicit specialisations of the
# primary templates of core/roughness/void_model.hpp): they see core headers
# only, and dem_roughness links them. Only dem_dim3 sees CGAL, only dem_io
# VTK and zlib, only dem_engine xsimd. dem_core is all of them.
add_library(dem_common STATIC
  core/common/data_directory.cpp
  core/common/option_range.cpp
)
target_compile_definitions(dem_common PRIVATE DEM_SOURCE_DATA_DIR="${DEM_DATA_DIR}"
                                              DEM_DATA_RELATIVE="${DEM_DATA_RELATIVE}"
                                              DEM_DATA_RELATIVE_TO_LIB="${DEM_DATA_RELATIVE_TO_LIB}")
target_link_libraries(dem_common PRIVATE ${CMAKE_DL_LIBS})
add_library(dem_geometry INTERFACE)
target_link_libraries(dem_geometry INTERFACE dem_common Eigen3::Eigen)

add_library(dem_dim2 STATIC
  dim2/void_model_2d.cpp
  dim2/gaps.cpp
  dim2/triangular_asperities.cpp
  dim2/drum.cpp
)
add_library(dem_dim3 STATIC
  dim3/void_model_3d.cpp
  dim3/delaunay_voids.cpp
)
target_link_libraries(dem_dim3 PRIVATE CGAL::CGAL OpenMP::OpenMP_CXX)

add_library(dem_engine STATIC
  core/engine/neighbor_list.cpp
  core/engine/contact_forces.cpp
  core/engine/law_pass.cpp
  core/engine/threads.cpp
  core/engine/law_pass_scalar.cpp
  core/engine/law_pass_sse2.cpp
  core/engine/law_pass_avx2.cpp
  core/engine/law_pass_avx512.cpp
  core/engine/narrow_phase_avx512.cpp
  core/engine/kick_drift_avx512.cpp
  core/engine/velocity_verlet.cpp
  core/engine/simulation.cpp
  core/engine/sampling.cpp
  core/engine/impact.cpp
  core/engine/material.cpp
)
# The contact law's vector pass: one file compiled for AVX2 + FMA (four
# lanes), one for AVX-512 (eight), each called only where the CPU has its
# instructions (core/engine/law_pass.cpp); the rest of the program stays
# portable x86-64. xsimd is header-only.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)
target_include_directories(dem_engine PRIVATE ${XSIMD_INCLUDE_DIR})
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(core/engine/law_pass_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  # GCC 12's AVX-512 headers set off -Wmaybe-uninitialized on their own
  # _mm512_undefined_* (GCC bug 105593, fixed in GCC 13).
  set(DEM_AVX512 -mavx512f -mavx512cd -mavx512dq -mavx512bw -mavx512vl -Wno-maybe-uninitialized)
  set_source_files_properties(core/engine/law_pass_avx512.cpp PROPERTIES COMPILE_OPTIONS "${DEM_AVX512}")
  # -ffp-contract=off: the narrow phase and the drift pass round as their
  # one-at-a-time forms do (narrow_phase_avx512.cpp, kick_drift_avx512.cpp).
  set_source_files_properties(core/engine/narrow_phase_avx512.cpp core/engine/kick_drift_avx512.cpp
                              PROPERTIES COMPILE_OPTIONS "${DEM_AVX512};-ffp-contract=off")
endif()
target_link_libraries(dem_engine PUBLIC dem_geometry OpenMP::OpenMP_CXX)

add_library(dem_roughness STATIC
  core/roughness/layers.cpp
  core/roughness/fold.cpp
  core/roughness/bounds.cpp
  core/roughness/slip_class.cpp
  core/roughness/roughness.cpp
)
target_link_libraries(dem_roughness PUBLIC dem_geometry dem_dim2 dem_dim3 OpenMP::OpenMP_CXX
                                    PRIVATE nlohmann_json::nlohmann_json)

add_library(dem_bases STATIC
  core/bases/lattice.cpp
  core/bases/base_checks.cpp
  core/bases/random_layer.cpp
  core/bases/poured.cpp
  core/bases/base_parameters.cpp
  core/bases/generate.cpp
  core/bases/design.cpp
)
target_link_libraries(dem_bases PUBLIC dem_roughness dem_engine)

add_library(dem_io STATIC
  core/io/particle_files/text_file.cpp
  core/io/particle_files/column_layout.cpp
  core/io/particle_files/column_text.cpp
  core/io/particle_files/lammps_contacts.cpp
  core/io/particle_files/lammps_dump.cpp
  core/io/particle_files/lammps_data.cpp
  core/io/particle_files/mercury_data.cpp
  core/io/particle_files/vtk_particles.cpp
  core/io/particle_files/particle_format.cpp
  core/io/base_file.cpp
  core/io/snapshot_series.cpp
  core/io/lammps_case.cpp
  core/io/output_lock.cpp
  core/io/output_folder.cpp
  core/io/base_csv.cpp
  core/io/roughness_report.cpp
  core/io/base_vtk.cpp
  core/io/base_picture.cpp
  core/io/polydata_file.cpp
  core/io/base_report.cpp
  core/io/gnuplot.cpp
  core/io/checkpoint.cpp
  core/io/particles_vtk.cpp
)
target_link_libraries(dem_io PUBLIC dem_bases PRIVATE nlohmann_json::nlohmann_json ${VTK_LIBRARIES} ZLIB::ZLIB)

add_library(dem_chute STATIC
  core/chute/sweep_results.cpp
  core/chute/chute_config.cpp
  core/chute/order_parameter.cpp
  core/chute/profiles.cpp
  core/chute/measures.cpp
  core/chute/steady_state.cpp
  core/chute/chute_experiment.cpp
  core/chute/chute_experiment_checkpoint.cpp
  core/chute/chute_measurements.cpp
  core/chute/chute_phases.cpp
  core/chute/sweep_plan.cpp
  core/chute/sweep_runner.cpp
  core/chute/run_size.cpp
  core/chute/analyze.cpp
  core/chute/lammps_engine.cpp
  core/chute/chute_output.cpp
)
target_link_libraries(dem_chute PUBLIC dem_io PRIVATE nlohmann_json::nlohmann_json)

set(DEM_LAYERS dem_common dem_dim2 dem_dim3 dem_engine dem_roughness dem_bases dem_io dem_chute)
foreach(t ${DEM_LAYERS})
  target_include_directories(${t} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${t} PRIVATE ${DEM_WARNINGS})
endforeach()
foreach(t dem_dim2 dem_dim3 dem_common)
  target_link_libraries(${t} PUBLIC Eigen3::Eigen)
endforeach()
add_library(dem_core INTERFACE)
target_link_libraries(dem_core INTERFACE dem_chute)

# --- The option layer: the options' tables shared by the commands and the ----
# Python module (options/; the module includes nothing of apps/) ------------
add_library(dem_options STATIC options/base_file_options.cpp options/base_request_options.cpp
            options/engine_options.cpp options/sweep_options.cpp)
target_link_libraries(dem_options PUBLIC dem_core Boost::program_options)
target_compile_options(dem_options PRIVATE ${DEM_WARNINGS})

# --- Applications: one core, instantiated twice --------------------------------
add_library(dem_apps STATIC apps/run.cpp apps/cli_roughness.cpp apps/cli_bounds.cpp
                     apps/cli_base.cpp apps/cli_chute.cpp apps/cli_sweep.cpp apps/resolve_base.cpp
                     apps/cli_analyze.cpp apps/config_options.cpp)
target_link_libraries(dem_apps PUBLIC dem_core dem_options PRIVATE Boost::program_options)
target_compile_options(dem_apps PRIVATE ${DEM_WARNINGS})
foreach(dim 2 3)
  add_executable(dem${dim}d apps/dem${dim}d.cpp apps/huge_pages.cpp)
  target_link_libraries(dem${dim}d PRIVATE dem_apps)
  target_compile_options(dem${dim}d PRIVATE ${DEM_WARNINGS})
endforeach()

# --- The Python module (python/; when pybind11 and numpy are there) -----------
# DEM_WITH_PYTHON says whether it is built: DEM_BUILD_PYTHON asks for it (on
# by default), and it is built when the interpreter, its headers, numpy and
# pybind11 are found (scripts/setup.sh installs them and names Debian's
# python3); off, nothing of Python is looked for.
option(DEM_BUILD_PYTHON "Build the Python module base_roughness (pybind11, numpy) when found" ON)
set(DEM_WITH_PYTHON OFF)
if(DEM_BUILD_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_Interpreter_FOUND AND Python3_Development.Module_FOUND AND Python3_NumPy_FOUND)
    set(PYBIND11_FINDPYTHON ON)  # pybind11 takes the Python3 found above
    find_package(pybind11 2.10 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(DEM_WITH_PYTHON ON)
    add_subdirectory(python)
  else()
    message(STATUS "Python module not built: needs python3-dev, python3-numpy and pybind11-dev")
  endif()
endif()

# --- Install: programs, library, headers, data, CMake package, pkg-config ----
include(cmake/install.cmake)

if(DEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DEM_FUZZ)
  add_subdirectory(fuzz)
endif()
