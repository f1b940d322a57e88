# The physics, the avoidance and the simulator, against independent truths.
tipover_add_test(test_statics SOURCES test_statics.cpp LIBS tipover_core)
tipover_add_test(test_dynamics SOURCES test_dynamics.cpp LIBS tipover_core)
tipover_add_test(test_invariance SOURCES test_invariance.cpp LIBS tipover_core)
tipover_add_test(test_criteria SOURCES test_criteria.cpp LIBS tipover_core)
tipover_add_test(test_criteria_moving SOURCES test_criteria_moving.cpp LIBS tipover_core)
tipover_add_test(test_no_allocation SOURCES test_no_allocation.cpp LIBS tipover_core tipover_allocation_counter)
tipover_add_test(test_avoidance SOURCES test_avoidance.cpp LIBS tipover_core tipover_allocation_counter)
tipover_add_test(test_simulate SOURCES test_simulate.cpp LIBS tipover_core tipover_allocation_counter)
tipover_add_test(test_margins SOURCES test_margins.cpp LIBS tipover_core tipover_allocation_counter)
tipover_add_test(test_table3_pinned SOURCES test_table3_pinned.cpp LIBS tipover_core)
tipover_add_test(test_sweep SOURCES test_sweep.cpp LIBS tipover_core tipover_allocation_counter)

# Our Newton–Euler against orocos KDL's, where KDL is installed.
if(TARGET tipover_kdl_arm)
  tipover_add_test(test_kdl_agreement SOURCES test_kdl_agreement.cpp LIBS tipover_kdl_arm)
else()
  message(STATUS "orocos KDL not found: test_kdl_agreement is not built")
endif()
