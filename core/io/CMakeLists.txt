# tipover_io: states, scenarios and reports as JSON, simulation results as CSV, shared by the
# CLI and the GUI. nlohmann_json is a private detail of the .cpp files.
find_package(nlohmann_json 3 REQUIRED)

add_library(tipover_io STATIC
  src/output_json.cpp
  src/margins_json.cpp
  src/state_json.cpp
  src/strict_json.cpp
  src/scenario_json.cpp
  src/suggestion_json.cpp
  src/file_io.cpp
  src/csv.cpp
  src/session_json.cpp
  src/map_spec_json.cpp
  src/map_json.cpp
  src/map_parts.cpp
  src/parts.cpp
  src/batch_json.cpp
)
target_include_directories(tipover_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tipover_io
  PUBLIC tipover_core tipover_loader
  PRIVATE nlohmann_json::nlohmann_json tipover_warnings)
