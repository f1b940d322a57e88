# Tipover Studio's window (Qt Test) on the offscreen platform: no display needed. With
# TIPOVER_GUI_TESTS_XVFB (scripts/test --sanitize) each runs a second time on a virtual X
# display (xvfb-run, the xcb platform, Mesa's software GL): a real GL context, created and
# destroyed with the window.
find_package(Qt6 REQUIRED COMPONENTS Test)
option(TIPOVER_GUI_TESTS_XVFB "Also run the GUI tests on Xvfb (xcb, Mesa software GL)" OFF)
if(TIPOVER_GUI_TESTS_XVFB)
  find_program(TIPOVER_XVFB_RUN xvfb-run REQUIRED)
endif()
# The environment of every test on Xvfb. Under the sanitizers Mesa's GL libraries are preloaded:
# the GLX loader dlcloses them at exit, and LeakSanitizer then reports their caches as leaks of
# "<unknown module>", which no suppression can name. Loaded for the whole run, they keep their
# names (tests/sanitizers/lsan.supp).
set(TIPOVER_XCB_TEST_ENV "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
if(TIPOVER_SANITIZE)
  find_file(TIPOVER_MESA_SWRAST swrast_dri.so
            PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri REQUIRED NO_DEFAULT_PATH)
  find_library(TIPOVER_MESA_GLX NAMES libGLX_mesa.so.0 REQUIRED)
  list(APPEND TIPOVER_XCB_TEST_ENV "LD_PRELOAD=${TIPOVER_MESA_SWRAST} ${TIPOVER_MESA_GLX}")
endif()

# tipover_add_qt_test(NAME): a Qt Test executable run on the offscreen platform.
function(tipover_add_qt_test name)
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE tipover_widgets tipover_warnings Qt6::Test)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/, header-only
  target_compile_definitions(${name} PRIVATE
    TIPOVER_SOURCE_MODELS_DIR="${TIPOVER_MODELS_SOURCE_DIR}"
    TIPOVER_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/models"
    TIPOVER_SHARED_MODELS_DIR="${TIPOVER_SHARED_MODELS_DIR}"
    TIPOVER_SESSIONS_DIR="${PROJECT_SOURCE_DIR}/resources/sessions"
    TIPOVER_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
  if(TIPOVER_GUI_TESTS_XVFB)
    add_test(NAME ${name}_xcb
             COMMAND ${TIPOVER_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
    set_tests_properties(${name}_xcb PROPERTIES
      ENVIRONMENT "${TIPOVER_XCB_TEST_ENV}" TIMEOUT 300 RUN_SERIAL ON)
  endif()
endfunction()

tipover_add_qt_test(test_gui_studio)
tipover_add_qt_test(test_gui_scenario)
tipover_add_qt_test(test_gui_base_plate)
tipover_add_qt_test(test_gui_worker)
tipover_add_qt_test(test_gui_files)
tipover_add_qt_test(test_gui_exports)
tipover_add_qt_test(test_gui_drag)
tipover_add_qt_test(test_gui_tooltips)
tipover_add_qt_test(test_gui_teaching)
tipover_add_qt_test(test_gui_avoid)
# The drag on a real display as well: the window shown, the GL view drawn (Mesa's software GL).
find_program(TIPOVER_XVFB_RUN_FOR_DRAG xvfb-run)
if(TIPOVER_XVFB_RUN_FOR_DRAG AND NOT TIPOVER_GUI_TESTS_XVFB)
  add_test(NAME test_gui_drag_xcb
           COMMAND ${TIPOVER_XVFB_RUN_FOR_DRAG} -a -s "-screen 0 1600x1000x24"
                   $<TARGET_FILE:test_gui_drag>)
  set_tests_properties(test_gui_drag_xcb PROPERTIES
    ENVIRONMENT "${TIPOVER_XCB_TEST_ENV}" TIMEOUT 300 RUN_SERIAL ON)
endif()
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_gui_files PRIVATE nlohmann_json::nlohmann_json)
tipover_add_qt_test(test_gui_maps)
tipover_add_qt_test(test_gui_joints)
tipover_add_qt_test(test_gui_undo)
tipover_add_qt_test(test_gui_hostile_sessions)
target_link_libraries(test_gui_hostile_sessions PRIVATE nlohmann_json::nlohmann_json)
# The window shown on screen needs a real GL context: these run on Xvfb only (the offscreen
# platform of Qt 6.4 crashes showing a QOpenGLWidget), built but skipped without xvfb-run.
find_program(TIPOVER_XVFB_RUN_FOR_SHOWN xvfb-run)
function(tipover_add_shown_window_test name)
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE tipover_widgets tipover_warnings Qt6::Test)
  if(TIPOVER_XVFB_RUN_FOR_SHOWN)
    add_test(NAME ${name} COMMAND ${TIPOVER_XVFB_RUN_FOR_SHOWN} -a -s "-screen 0 1600x1000x24"
                                  $<TARGET_FILE:${name}>)
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "${TIPOVER_XCB_TEST_ENV}" TIMEOUT 300 RUN_SERIAL ON)
  else()
    message(STATUS "xvfb-run not found: ${name} is built but not run")
  endif()
endfunction()
tipover_add_shown_window_test(test_gui_layout)
# The Explain overlay in the shown window.
tipover_add_shown_window_test(test_gui_explain)
