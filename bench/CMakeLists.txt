find_package(benchmark REQUIRED)

# R_a of random 3D monolayers of 10^4, 10^5 and 10^6 particles
# (triangulation included).
add_executable(bench_roughness bench_roughness.cpp)
target_link_libraries(bench_roughness PRIVATE dem_core benchmark::benchmark)
target_compile_options(bench_roughness PRIVATE ${DEM_WARNINGS})

# DEM engine throughput on the paper's chute cases (see bench_engine.cpp).
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE dem_core)
target_compile_options(bench_engine PRIVATE ${DEM_WARNINGS})

# Its options are checked before anything runs: a bad one gives the usage
# and exit status 2 (no timing, so this is a test, not a benchmark).
if(DEM_BUILD_TESTS)
  foreach(bad "--tiles;2" "--case;chute3d-large;--tiles;0" "--case;chute3d-large;--tiles;3x0"
              "--case;chute3d-large;--tiles;3y2" "--case;chute3d-large;--tiles;3x2x1" "--steps;many"
              "--steps;5x" "--develop-steps;1e9" "--settle-steps;-3" "--threads;1,x" "--case;chute4d")
    string(REPLACE ";" "_" name "${bad}")
    add_test(NAME bench.engine_refuses${name}
             COMMAND sh -c "out=$(\"$0\" \"$@\" 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 2 ] && echo \"$out\" | grep -q 'usage: bench_engine'"
                     $<TARGET_FILE:bench_engine> ${bad})
  endforeach()
endif()
