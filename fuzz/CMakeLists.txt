# libFuzzer targets (clang only; dev/fuzz.sh builds and runs them).
foreach(target fuzz_base_file fuzz_checkpoint fuzz_snapshots)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dem_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The config file through the chute command itself.
add_executable(fuzz_config fuzz_config.cpp)
target_link_libraries(fuzz_config PRIVATE dem_apps dem_core Boost::program_options)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer)
