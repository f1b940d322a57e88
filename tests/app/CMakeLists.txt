# The app layer: model names, opening robots (base plates), initial states, verdicts.
tipover_add_test(test_app SOURCES test_app.cpp LIBS tipover_app)
tipover_add_test(test_unloaded_ground SOURCES test_unloaded_ground.cpp LIBS tipover_app)
tipover_add_test(test_joint_torque_rows SOURCES test_joint_torque_rows.cpp LIBS tipover_app)
tipover_add_test(test_workspace_map SOURCES test_workspace_map.cpp LIBS tipover_app)
tipover_add_test(test_drag SOURCES test_drag.cpp LIBS tipover_app)
tipover_add_test(test_definitions SOURCES test_definitions.cpp LIBS tipover_app)
tipover_add_test(test_explain SOURCES test_explain.cpp LIBS tipover_app)
