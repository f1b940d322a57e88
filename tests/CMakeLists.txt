# The tests mirror the parts: core/, loader/, io/, cli/, render/, widgets/.
find_package(GTest REQUIRED)
include(GoogleTest)

# The folder of third-party models (../shared/models beside the checkout); tests that need it
# skip with a message when it is absent.
get_filename_component(TIPOVER_SHARED_MODELS_DIR "${CMAKE_SOURCE_DIR}/../shared/models" ABSOLUTE)

# tipover_add_test(NAME SOURCES... LIBS...): one GoogleTest executable registered with ctest.
function(tipover_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} tipover_test_support tipover_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TIPOVER_TEST_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/models"
    TIPOVER_SHARED_MODELS_DIR="${TIPOVER_SHARED_MODELS_DIR}"
    TIPOVER_SOURCE_MODELS_DIR="${TIPOVER_MODELS_SOURCE_DIR}"
    TIPOVER_SESSIONS_DIR="${PROJECT_SOURCE_DIR}/resources/sessions"
    TIPOVER_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# A test that runs the `tipover` program.
function(tipover_add_cli_test name)
  tipover_add_test(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE TIPOVER_CLI_PATH="$<TARGET_FILE:tipover>")
  add_dependencies(${name} tipover)
endfunction()

add_subdirectory(core)
add_subdirectory(loader)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(cli)
if(TARGET tipover_render)
  add_subdirectory(render)
endif()
if(TARGET tipover_widgets)
  add_subdirectory(widgets)
  add_subdirectory(soak)
endif()
