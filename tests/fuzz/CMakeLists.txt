# libFuzzer targets, one per reader (TIPOVER_FUZZ, clang; scripts/fuzz builds and runs them).
# Each links the fuzzer's main: `fuzz_state CORPUS... -max_total_time=60`.
add_library(tipover_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(tipover_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tipover_fuzz_support PUBLIC tipover_io tipover_loader PRIVATE tipover_warnings)

foreach(reader state scenario session map_spec profile urdf)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE tipover_fuzz_support tipover_warnings)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  list(APPEND tipover_fuzz_targets fuzz_${reader})
endforeach()
add_custom_target(fuzz_targets DEPENDS ${tipover_fuzz_targets})
