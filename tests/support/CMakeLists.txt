# tipover_test_support: the independent truths the tests compare against (a reference
# Newton–Euler and d'Alembert sum, random models, the paper robot) and, where orocos KDL is
# installed, the arm as a KDL chain. Included as "support/...". The benchmark uses it too.
add_library(tipover_test_support STATIC
  reference.cpp
  random_model.cpp
)
target_include_directories(tipover_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tipover_test_support PUBLIC tipover_core tipover_loader PRIVATE tipover_warnings)

# Interposes malloc: linked only into the tests that count allocations.
add_library(tipover_allocation_counter STATIC allocation_counter.cpp)
target_include_directories(tipover_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tipover_allocation_counter PRIVATE tipover_warnings)

find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_library(tipover_kdl_arm STATIC kdl_arm.cpp)
  target_include_directories(tipover_kdl_arm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_include_directories(tipover_kdl_arm SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(tipover_kdl_arm PUBLIC tipover_core ${orocos_kdl_LIBRARIES} PRIVATE tipover_warnings)
endif()
