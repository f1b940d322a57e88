# tipover_picture: a map's heat map (or curve) as PNG or SVG, drawn with QPainter. Links only
# Qt6::Gui and Qt6::Svg (the io layer for a map's layout; the app layer and the scene for the
# PDF report), so that the CLI can draw without the widgets.
find_package(Qt6 6.2 REQUIRED COMPONENTS Gui Svg)

add_library(tipover_picture STATIC
  include/tipover/picture/heat_map.hpp
  include/tipover/picture/heat_map_painter.hpp
  include/tipover/picture/map_picture.hpp
  src/heat_map.cpp
  src/heat_map_parts.cpp
  src/map_picture.cpp
  include/tipover/picture/report_pdf.hpp
  src/report_pdf.cpp
  src/report_views.cpp
  src/report_charts.cpp
)
target_include_directories(tipover_picture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tipover_picture PUBLIC tipover_io tipover_app tipover_scene Qt6::Gui PRIVATE Qt6::Svg tipover_warnings)
