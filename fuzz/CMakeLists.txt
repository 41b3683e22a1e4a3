# libFuzzer targets (clang only; scripts/fuzz.sh builds and runs them).
foreach(target fuzz_base_file fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dem_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
