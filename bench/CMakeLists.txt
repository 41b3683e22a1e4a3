find_package(benchmark REQUIRED)

# R_a of random 3D monolayers of 10^4, 10^5 and 10^6 particles
# (triangulation included).
add_executable(bench_roughness bench_roughness.cpp)
target_link_libraries(bench_roughness PRIVATE dem_core benchmark::benchmark)
target_compile_options(bench_roughness PRIVATE ${DEM_WARNINGS})
