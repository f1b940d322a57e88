cmake_minimum_required(VERSION 3.25)
project(TipoverStudio VERSION 0.1.0 DESCRIPTION "Live tip-over stability of wheeled mobile manipulators" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/TipoverWarnings.cmake)
include(cmake/TipoverSanitizers.cmake)
include(cmake/TipoverManPage.cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

option(TIPOVER_BUILD_TESTS "Build the test suite" ON)
# The benchmark compares our Newton–Euler with orocos KDL's: on by default where both
# Google Benchmark and KDL are found.
find_package(benchmark QUIET)
find_package(orocos_kdl QUIET)
if(benchmark_FOUND AND orocos_kdl_FOUND)
  set(tipover_bench_default ON)
else()
  set(tipover_bench_default OFF)
endif()
option(TIPOVER_BENCH "Build tipover-bench (needs Google Benchmark and orocos KDL)" ${tipover_bench_default})
if(NOT tipover_bench_default AND NOT TIPOVER_BENCH)
  message(STATUS "tipover-bench is not built: it needs libbenchmark-dev and liborocos-kdl-dev")
endif()

# Where the built-in models live: the source tree for the build, the share folder once installed.
set(TIPOVER_MODELS_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")
set(TIPOVER_MODELS_INSTALL_DIR "${CMAKE_INSTALL_FULL_DATADIR}/tipover-studio/models")
# A package's programs look for the models only where they are installed, never in the tree
# they were built from (scripts/package; the tests need the source tree, so none are built).
option(TIPOVER_PACKAGE_BUILD "Build for a package: models from the install folder only, no tests" OFF)
if(TIPOVER_PACKAGE_BUILD)
  set(TIPOVER_MODELS_SOURCE_DIR "${TIPOVER_MODELS_INSTALL_DIR}")
  set(TIPOVER_BUILD_TESTS OFF CACHE BOOL "Build the test suite" FORCE)
endif()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)

if(TIPOVER_BUILD_TESTS OR TIPOVER_BENCH)
  add_subdirectory(tests/support)
endif()
if(TIPOVER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TIPOVER_BENCH)
  add_subdirectory(bench)
endif()
if(TIPOVER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tipover-studio/models)
install(DIRECTORY resources/scenarios/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tipover-studio/resources/scenarios)
include(cmake/TipoverPackage.cmake)
