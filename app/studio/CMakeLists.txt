# tipover-studio: the desktop application.
add_executable(tipover-studio main.cpp)
target_link_libraries(tipover-studio PRIVATE tipover_widgets)
target_link_libraries(tipover-studio PRIVATE tipover_warnings)
install(TARGETS tipover-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
tipover_man_page(tipover-studio ENV QT_QPA_PLATFORM=offscreen
  SUMMARY "live tip-over stability of a wheeled mobile manipulator"
  EXTRA ${PROJECT_SOURCE_DIR}/packaging/tipover-studio.1.extra)
add_subdirectory(${PROJECT_SOURCE_DIR}/packaging ${CMAKE_CURRENT_BINARY_DIR}/packaging)
