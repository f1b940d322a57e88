add_subdirectory(cli)
if(TARGET tipover_widgets)
  add_subdirectory(studio)
endif()
