# The `tipover` program, run as a user runs it; the paper's cases through it.
find_package(nlohmann_json 3 REQUIRED)
tipover_add_cli_test(test_cli SOURCES test_cli.cpp LIBS tipover_io nlohmann_json::nlohmann_json)
tipover_add_cli_test(test_paper_cases SOURCES test_paper_cases.cpp LIBS tipover_io)
tipover_add_cli_test(test_margins_cli SOURCES test_margins_cli.cpp LIBS nlohmann_json::nlohmann_json)
tipover_add_cli_test(test_suggest_cli SOURCES test_suggest_cli.cpp LIBS nlohmann_json::nlohmann_json)
tipover_add_cli_test(test_map_cli SOURCES test_map_cli.cpp LIBS nlohmann_json::nlohmann_json)
tipover_add_cli_test(test_hostile_inputs SOURCES test_hostile_inputs.cpp LIBS nlohmann_json::nlohmann_json)
tipover_add_cli_test(test_report_cli SOURCES test_report_cli.cpp LIBS nlohmann_json::nlohmann_json)
# main's exit status for each kind of failure, with the CLI's own exit_status.cpp.
tipover_add_test(test_exit_status
  SOURCES test_exit_status.cpp ${PROJECT_SOURCE_DIR}/app/cli/exit_status.cpp
  LIBS tipover_io tipover_loader)
target_include_directories(test_exit_status PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
