# The label placement of the 3D view (no GL).
tipover_add_test(test_label_layout SOURCES test_label_layout.cpp LIBS tipover_scene)

# The renderer drawn through OSMesa (no display, no Qt).
find_library(OSMESA_LIBRARY OSMesa)
if(OSMESA_LIBRARY)
  tipover_add_test(test_renderer SOURCES test_renderer.cpp LIBS tipover_render tipover_io ${OSMESA_LIBRARY})
else()
  message(STATUS "OSMesa not found (libosmesa6-dev): test_renderer is not built")
endif()
# The scene's geometry (no GL).
tipover_add_test(test_tilt SOURCES test_tilt.cpp LIBS tipover_scene tipover_app)
tipover_add_test(test_travel_scene SOURCES test_travel_scene.cpp LIBS tipover_scene tipover_app)
# The PDF report's robot drawing: meshes as their triangles (the picture library's own header).
tipover_add_test(test_report_faces SOURCES test_report_faces.cpp LIBS tipover_picture)
target_include_directories(test_report_faces PRIVATE ${PROJECT_SOURCE_DIR}/widgets/picture/src)
