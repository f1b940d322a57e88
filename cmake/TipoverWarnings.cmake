# tipover_warnings: the warning flags every target of the project builds with, set once.
# TIPOVER_WERROR turns them into errors (CI builds with it on).
option(TIPOVER_WERROR "Treat compiler warnings as errors" OFF)

add_library(tipover_warnings INTERFACE)
target_compile_options(tipover_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(TIPOVER_WERROR)
  target_compile_options(tipover_warnings INTERFACE -Werror)
endif()
