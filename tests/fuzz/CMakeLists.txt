# libFuzzer targets (clang only): -DMIDAIR_FUZZ=ON with CXX=clang++. The library and the CLI
# are built with -fsanitize=fuzzer-no-link,address,undefined (set in the top-level file).
foreach(target launch cli points)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE midair_cli_lib midair_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
