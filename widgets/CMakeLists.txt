# The parts of Tipover Studio's window, each its own target, arrows one way:
#   scene/   tipover_scene    what the 3D view draws, built from a report (no Qt, no GL)
#   render/  tipover_render   the OpenGL renderer and the meshes it draws (read by the loader)
#   picture/ tipover_picture  a map as PNG or SVG (Qt Gui and Svg only), for the CLI
#   .        tipover_widgets  the Qt panels, views and the main window
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(picture)

find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Charts OpenGL OpenGLWidgets Svg)

add_library(tipover_widgets STATIC
  include/tipover/widgets/avoidance_panel.hpp
  include/tipover/widgets/base_plate.hpp
  include/tipover/widgets/edit_commands.hpp
  include/tipover/widgets/chart_axes.hpp
  include/tipover/widgets/joint_torque_table.hpp
  include/tipover/widgets/legend_line.hpp
  include/tipover/widgets/main_window.hpp
  include/tipover/widgets/map_panel.hpp
  include/tipover/widgets/map_runner.hpp
  include/tipover/widgets/margins_panel.hpp
  include/tipover/widgets/model_panel.hpp
  include/tipover/widgets/panels.hpp
  include/tipover/widgets/playback.hpp
  include/tipover/widgets/report_models.hpp
  include/tipover/widgets/result_views.hpp
  include/tipover/widgets/robot_view.hpp
  include/tipover/widgets/sigma_history.hpp
  include/tipover/widgets/simulation_runner.hpp
  include/tipover/widgets/studio_document.hpp
  include/tipover/widgets/timeline.hpp
  include/tipover/widgets/teaching.hpp
  src/avoidance_panel.cpp
  src/base_plate.cpp
  src/edit_commands.cpp
  src/chart_axes.cpp
  src/main_window.cpp
  src/main_window_exports.cpp
  src/main_window_layout.cpp
  src/heat_map_view.cpp
  src/joint_torque_table.cpp
  src/map_panel.cpp
  src/map_panel_ground.cpp
  src/map_runner.cpp
  src/margins_panel.cpp
  src/model_panel.cpp
  src/panels.cpp
  src/playback.cpp
  src/criteria_rows.cpp
  src/report_models.cpp
  src/result_views.cpp
  src/robot_view.cpp
  src/session.cpp
  src/sigma_history.cpp
  src/simulation_runner.cpp
  src/studio_document.cpp
  src/timeline.cpp
  src/teaching.cpp
)
set_target_properties(tipover_widgets PROPERTIES AUTOMOC ON)
target_include_directories(tipover_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tipover_widgets
  PUBLIC tipover_scene tipover_render tipover_app tipover_picture Qt6::Widgets Qt6::Charts Qt6::OpenGL Qt6::OpenGLWidgets
  PRIVATE Qt6::Svg tipover_warnings)
