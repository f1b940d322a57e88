# tipover: the command-line front end (model, eval) over the app layer (tipover_app).
add_executable(tipover
  main.cpp
  model_text.cpp
  table3_text.cpp
  margins_command.cpp
  sweep_commands.cpp
  batch_command.cpp
  progress.cpp
  fig5_command.cpp
  exit_status.cpp
  figure_csv.cpp
  suggest_command.cpp
  report_command.cpp
)
target_compile_definitions(tipover PRIVATE TIPOVER_VERSION="${PROJECT_VERSION}")
target_link_libraries(tipover PRIVATE tipover_app tipover_picture)
target_link_libraries(tipover PRIVATE tipover_warnings)
install(TARGETS tipover RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
tipover_man_page(tipover SUBCOMMANDS
  SUMMARY "tip-over stability of a wheeled mobile manipulator, from the command line"
  EXTRA ${PROJECT_SOURCE_DIR}/packaging/tipover.1.extra)
