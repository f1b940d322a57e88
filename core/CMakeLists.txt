# tipover_core: the physics, Eigen only.
add_library(tipover_core STATIC
  src/errors.cpp
  src/geometry.cpp
  src/model.cpp
  src/parameters.cpp
  src/state.cpp
  src/evaluate.cpp
  src/body_loads.cpp
  src/avoidance.cpp
  src/avoidance_plan.cpp
  src/recovery.cpp
  src/margins.cpp
  src/simulate.cpp
  src/scenario_validation.cpp
  src/scenario_motion.cpp
  src/rate_solver.cpp
  src/halfspace_projection.cpp
  src/parallel.cpp
  src/sweep.cpp
  src/position_ik.cpp
  src/paper_cases.cpp
)
target_include_directories(tipover_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tipover_core PUBLIC Eigen3::Eigen PRIVATE tipover_warnings)

add_subdirectory(loader)
add_subdirectory(io)
add_subdirectory(app)
