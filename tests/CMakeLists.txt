find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: typed over Dim = 2, 3 where the physics is shared (tests/dims.hpp),
# plain TESTs in dim2/ and dim3/ for what exists in one dimension only.
add_executable(dem_tests
  core/roughness/roughness_invariance_test.cpp
  core/roughness/closed_forms_test.cpp
  core/roughness/layers_test.cpp
  core/common/allocation_test.cpp
  core/common/huge_pages_test.cpp
  core/geometry/bond_order_test.cpp
  options/option_table_test.cpp
  core/io/base_csv_test.cpp
  core/io/base_vtk_test.cpp
  core/io/gnuplot_test.cpp
  core/io/base_formats_test.cpp
  core/io/lammps_case_test.cpp
  core/io/lammps_contacts_test.cpp
  core/engine/contact_law_test.cpp
  core/engine/law_pass_test.cpp
  core/engine/narrow_phase_test.cpp
  core/engine/kick_drift_test.cpp
  core/engine/linear_law_test.cpp
  core/engine/rolling_resistance_test.cpp
  core/engine/threads_test.cpp
  core/engine/conservation_test.cpp
  core/engine/boundaries_test.cpp
  core/engine/neighbor_list_test.cpp
  core/engine/sampling_test.cpp
  core/engine/input_checks_test.cpp
  core/engine/turning_base_test.cpp
  core/engine/every_law_test.cpp
  core/engine/reference_forces_test.cpp
  core/engine/mass_velocity_damping_test.cpp
  core/bases/generate_test.cpp
  core/bases/base_parameters_test.cpp
  core/bases/base_checks_test.cpp
  core/bases/design_test.cpp
  core/chute/chute_config_test.cpp
  core/chute/chute_experiment_test.cpp
  core/chute/chute_measurements_test.cpp
  core/chute/chute_phases_test.cpp
  core/chute/steady_state_test.cpp
  core/chute/measures_test.cpp
  core/chute/sweep_plan_test.cpp
  core/chute/sweep_runner_test.cpp
  core/chute/run_size_test.cpp
  core/chute/bagnold_test.cpp
  core/chute/rheology_test.cpp
  core/chute/order_parameter_test.cpp
  bench/chute_case_test.cpp
  dim2/critical_length_test.cpp
  dim2/profile_bases_test.cpp
  dim3/delaunay_voids_test.cpp
  dim3/critical_area_test.cpp
)
target_include_directories(dem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem_tests PRIVATE dem_core dem_options GTest::gtest GTest::gtest_main ${VTK_LIBRARIES})
target_compile_options(dem_tests PRIVATE ${DEM_WARNINGS})
target_compile_definitions(dem_tests PRIVATE DEM_TEST_DATA_DIR="${DEM_DATA_DIR}"
                                            DEM_TEST_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(dem_tests DISCOVERY_TIMEOUT 60)

# The programs' allocation functions, in an executable of their own (they
# replace operator new for the whole program); not under the sanitizers,
# whose allocator they would hide.
if(NOT DEM_SANITIZE)
  add_executable(huge_pages_test apps/huge_pages_test.cpp ${PROJECT_SOURCE_DIR}/apps/huge_pages.cpp)
  target_include_directories(huge_pages_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  target_link_libraries(huge_pages_test PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_options(huge_pages_test PRIVATE ${DEM_WARNINGS})
  gtest_discover_tests(huge_pages_test)
endif()

# The sweep functions of the figure scripts (paper/lib/sweeps.sh), which run
# dem2d (a command-line test: not in the sanitizer build, which has no programs).
add_test(NAME cli.paper_sweeps
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper/sweeps_test.sh $<TARGET_FILE:dem2d>)

# A pytest suite of tests/python, against the programs (DEM2D, DEM3D), with
# the module's build folder on PYTHONPATH where it is built.
function(add_pytest_suite suite)
  set(env "DEM2D=$<TARGET_FILE:dem2d>;DEM3D=$<TARGET_FILE:dem3d>;DEM_DATA_DIR=${DEM_DATA_DIR}")
  if(DEM_WITH_PYTHON)
    list(PREPEND env "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  endif()
  add_test(NAME python.${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT "${env}")
endfunction()

# The command-line tests (cli_*): the executables on good and bad input
# (exit codes, messages, outputs), each check its own test. They need an
# interpreter with pytest, not the module: registered with or without it.
if(NOT Python3_Interpreter_FOUND)
  find_package(Python3 COMPONENTS Interpreter)
endif()
if(Python3_Interpreter_FOUND)
  foreach(suite cli_roughness cli_chute cli_sweep cli_analyze cli_kill_anywhere cli_lammps)
    add_pytest_suite(${suite})
  endforeach()
endif()

# The Python module (pytest), against the programs.
if(DEM_WITH_PYTHON)
  foreach(suite roughness files chute figure_scripts docs pip_install)
    add_pytest_suite(${suite})
  endforeach()
  # The example script: a poured base drawn to a PNG (matplotlib).
  add_test(NAME python.example
           COMMAND sh -c "d=$(mktemp -d) && trap 'rm -rf $d' EXIT && \"$0\" \"$1\" \"$d/b.png\" --box-dp 10 6 | grep 'R_a = ' >/dev/null && [ \"$(head -c 4 \"$d/b.png\" | tail -c 3)\" = PNG ]"
                   ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/poured_base_roughness.py)
  set_tests_properties(python.example PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DEM_DATA_DIR=${DEM_DATA_DIR}")
  # Install into a temporary prefix and use it from outside the trees.
  add_test(NAME install.prefix
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE} ${DEM_PYTHON_INSTALL_DIR})
endif()

# The folders of core/ as layers: no include runs back up (tests/layering_test.sh).
add_test(NAME layering.includes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layering.links COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR}
                                     ${PROJECT_BINARY_DIR})
