# tipover_app: what both front ends do (the CLI and Tipover Studio): resolve a model name,
# open a robot with its profile or a base plate, its initial state, the robot a scenario
# names, and the criteria's verdicts on a report. No Qt.
add_library(tipover_app STATIC
  src/robot.cpp
  src/map_request.cpp
  src/joint_torques.cpp
  src/margin_words.cpp
  src/model_summary.cpp
  src/verdicts.cpp
  src/report_content.cpp
  src/drag.cpp
  src/definitions.cpp
  src/recovery_words.cpp
  src/auto_avoid.cpp
  src/explain.cpp
  src/travel.cpp
)
target_include_directories(tipover_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tipover_app
  PUBLIC tipover_core tipover_loader tipover_io
  PRIVATE tipover_warnings)
