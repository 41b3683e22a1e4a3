# The C++ example against the installed library:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(base_roughness_example LANGUAGES CXX)
find_package(base_roughness_dem 0.1 CONFIG REQUIRED)
add_executable(base_roughness_example base_roughness_example.cpp)
target_link_libraries(base_roughness_example PRIVATE base_roughness_dem::dem)
