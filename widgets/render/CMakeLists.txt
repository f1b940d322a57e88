# tipover_render: an OpenGL 2.1 renderer of a Scene that needs only a current context, and
# the triangle meshes it draws (read by the loader). No Qt. The GL entry points come from
# the program: Qt's (libGL) in the studio, OSMesa's in the rendering test.

add_library(tipover_render STATIC
  src/mesh_library.cpp
  src/scene_renderer.cpp
)
target_include_directories(tipover_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tipover_render PUBLIC tipover_scene tipover_loader PRIVATE tipover_warnings)
