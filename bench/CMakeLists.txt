# tipover-bench: timings of one evaluation, the arm's Newton–Euler recursion (beside orocos
# KDL's ChainIdSolver_RNE), the avoidance step and a paper case.
find_package(benchmark REQUIRED)

add_executable(tipover-bench
  bench_evaluate.cpp
  bench_avoidance.cpp
  bench_margins.cpp
  bench_simulate.cpp
  bench_sweep.cpp
)
target_link_libraries(tipover-bench PRIVATE tipover_test_support tipover_kdl_arm benchmark::benchmark tipover_warnings)
# The tree robot written for the tests (BM_EvaluateDualArm).
target_compile_definitions(tipover-bench PRIVATE
  TIPOVER_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/models")

# tipover-bench-studio: one slider edit through Tipover Studio's document to every view,
# on the offscreen platform.
add_executable(tipover-bench-studio bench_studio.cpp)
target_link_libraries(tipover-bench-studio PRIVATE tipover_widgets benchmark::benchmark tipover_warnings)
