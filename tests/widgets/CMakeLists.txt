# Tipover Studio's window (Qt Test) on the offscreen platform: no display needed.
find_package(Qt6 REQUIRED COMPONENTS Test)

# tipover_add_qt_test(NAME): a Qt Test executable run on the offscreen platform.
function(tipover_add_qt_test name)
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE tipover_widgets tipover_warnings Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    TIPOVER_SOURCE_MODELS_DIR="${TIPOVER_MODELS_SOURCE_DIR}"
    TIPOVER_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/models"
    TIPOVER_SHARED_MODELS_DIR="${TIPOVER_SHARED_MODELS_DIR}"
    TIPOVER_SESSIONS_DIR="${PROJECT_SOURCE_DIR}/resources/sessions")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endfunction()

tipover_add_qt_test(test_gui_studio)
tipover_add_qt_test(test_gui_scenario)
tipover_add_qt_test(test_gui_base_plate)
tipover_add_qt_test(test_gui_worker)
tipover_add_qt_test(test_gui_files)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_gui_files PRIVATE nlohmann_json::nlohmann_json)
tipover_add_qt_test(test_gui_maps)
