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
