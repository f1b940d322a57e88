# The soak of the GUI's auto-avoid: run by scripts/soak, not by ctest (ten minutes of simulated
# time).
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(soak_auto_avoid soak_auto_avoid.cpp)
target_link_libraries(soak_auto_avoid PRIVATE tipover_widgets tipover_warnings Qt6::Test)
