# Desktop integration: the menu entry, the icon, the AppStream metainfo, the copyright file
# (Debian's machine-readable form, pointing at the LICENSE) and the example sessions (the app, the CLI, their man pages and the models install from their own folders).
install(FILES tipover-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES tipover-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
configure_file(tipover-studio.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/tipover-studio.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tipover-studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/sessions/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tipover-studio/sessions)
install(FILES ${PROJECT_SOURCE_DIR}/docs/state-format.md ${PROJECT_SOURCE_DIR}/docs/profile-format.md
              ${PROJECT_SOURCE_DIR}/docs/scenario-format.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tipover-studio)
install(FILES copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tipover-studio)
