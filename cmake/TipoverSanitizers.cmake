# Builds for finding memory and undefined-behaviour errors, set once for every target.
# TIPOVER_SANITIZE: AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer, every
# UB report an error (scripts/test --sanitize). TIPOVER_FUZZ: the libFuzzer targets of
# tests/fuzz, every library instrumented for coverage as well (clang; scripts/fuzz).
option(TIPOVER_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(TIPOVER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)

if(TIPOVER_SANITIZE OR TIPOVER_FUZZ)
  set(tipover_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  # -O1 (after the build type's -O3, so it wins): a sanitized -O3 build of the Eigen-heavy
  # core takes several times as long to compile, for little. -g1: file and line in reports.
  add_compile_options(${tipover_sanitizers} -O1 -g1)
  add_link_options(${tipover_sanitizers})
endif()
if(TIPOVER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TIPOVER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
