# tipover: the command-line front end (model, eval) over the app layer (tipover_app).
add_executable(tipover
  main.cpp
  model_text.cpp
)
target_link_libraries(tipover PRIVATE tipover_app)
target_link_libraries(tipover PRIVATE tipover_warnings)
install(TARGETS tipover RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
