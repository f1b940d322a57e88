find_package(nlohmann_json 3 REQUIRED)
tipover_add_test(test_state_json SOURCES test_state_json.cpp LIBS tipover_io nlohmann_json::nlohmann_json)
tipover_add_test(test_file_io SOURCES test_file_io.cpp LIBS tipover_io)
tipover_add_test(test_session_json SOURCES test_session_json.cpp LIBS tipover_io)
