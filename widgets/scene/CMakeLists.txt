# tipover_scene: what the 3D view draws, as plain data built from the loader's description
# and the core's report (the Explain overlay from the app layer's explain()), and the orbit
# camera. No Qt, no OpenGL, no mesh files.
add_library(tipover_scene STATIC
  src/camera.cpp
  src/explain_overlay.cpp
  src/label_layout.cpp
  src/scene.cpp
  src/tilt.cpp
  src/travel_scene.cpp
)
target_include_directories(tipover_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tipover_scene PUBLIC tipover_core tipover_loader tipover_app PRIVATE tipover_warnings)
