# Man pages written from the programs' own --help, so they cannot drift from it.
#
# As a module: tipover_man_page(TARGET SUMMARY "one line" [SUBCOMMANDS] [EXTRA file.roff]
# [ENV VAR=VALUE...]) runs the built TARGET with --help after each link (and, with
# SUBCOMMANDS, 'TARGET <command> --help' for every command its help lists), writes
# TARGET.1.gz and installs it in share/man/man1. EXTRA is roff appended as it is (FILES,
# ENVIRONMENT, EXIT STATUS, SEE ALSO). Off with -DTIPOVER_MAN_PAGES=OFF.
#
# As a script (cmake -P, run by that rule): PROGRAM, NAME, SUMMARY, VERSION, OUTPUT,
# SUBCOMMANDS (ON/OFF), EXTRA (optional), ENV (VAR=VALUE|VAR=VALUE...).

if(NOT CMAKE_SCRIPT_MODE_FILE)
  option(TIPOVER_MAN_PAGES "Write man pages from the programs' --help (share/man/man1)" ON)
  set(TIPOVER_MAN_PAGE_SCRIPT "${CMAKE_CURRENT_LIST_FILE}")

  function(tipover_man_page target)
    cmake_parse_arguments(PARSE_ARGV 1 arg "SUBCOMMANDS" "SUMMARY;EXTRA" "ENV")
    if(NOT TIPOVER_MAN_PAGES)
      return()
    endif()
    find_program(TIPOVER_GZIP gzip REQUIRED)
    set(page "${CMAKE_CURRENT_BINARY_DIR}/${target}.1")
    set(depends ${target} "${TIPOVER_MAN_PAGE_SCRIPT}")
    if(arg_EXTRA)
      get_filename_component(arg_EXTRA "${arg_EXTRA}" ABSOLUTE)
      list(APPEND depends "${arg_EXTRA}")
    endif()
    if(arg_SUBCOMMANDS)
      set(subcommands ON)
    else()
      set(subcommands OFF)
    endif()
    # A sanitized build's leak report at exit must not fail the build of a man page.
    list(JOIN arg_ENV "|" environment)
    set(environment "ASAN_OPTIONS=detect_leaks=0|${environment}")
    add_custom_command(OUTPUT "${page}.gz"
      COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:${target}>" "-DNAME=${target}"
              "-DSUMMARY=${arg_SUMMARY}" "-DVERSION=${PROJECT_VERSION}" "-DOUTPUT=${page}"
              "-DSUBCOMMANDS=${subcommands}" "-DEXTRA=${arg_EXTRA}" "-DENV=${environment}"
              -P "${TIPOVER_MAN_PAGE_SCRIPT}"
      COMMAND "${TIPOVER_GZIP}" -9nf "${page}"
      DEPENDS ${depends}
      COMMENT "Man page ${target}(1) from '${target} --help'"
      VERBATIM)
    add_custom_target(${target}-man ALL DEPENDS "${page}.gz")
    install(FILES "${page}.gz" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endfunction()
  return()
endif()

# --- script mode --------------------------------------------------------------

string(REPLACE "|" ";" ENV "${ENV}")
foreach(assignment IN LISTS ENV)
  if(assignment MATCHES "^([A-Za-z_][A-Za-z0-9_]*)=(.*)$")
    set(ENV{${CMAKE_MATCH_1}} "${CMAKE_MATCH_2}")
  endif()
endforeach()

# The help text of PROGRAM ARGS..., or a fatal error naming the command.
function(help_of out)
  execute_process(COMMAND "${PROGRAM}" ${ARGN} --help
    OUTPUT_VARIABLE text ERROR_VARIABLE errors RESULT_VARIABLE status)
  if(NOT status EQUAL 0 OR text STREQUAL "")
    list(JOIN ARGN " " words)
    message(FATAL_ERROR "'${NAME} ${words} --help' failed (${status}): ${errors}")
  endif()
  # Qt's parser names the program by the path it was run as.
  string(REPLACE "${PROGRAM}" "${NAME}" text "${text}")
  string(REGEX REPLACE "\n+$" "" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Text as roff, kept line for line (no filling: the help's columns stay).
function(roff_lines out text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  # A line that starts with . or ' would be read as a request.
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} ".nf\n${text}\n.fi\n" PARENT_SCOPE)
endfunction()

help_of(main_help)
string(TOUPPER "${NAME}" title)
string(REPLACE "-" "\\-" roff_name "${NAME}")
set(page ".\\\" Written by cmake/TipoverManPage.cmake from '${NAME} --help'.\n")
string(APPEND page ".TH ${title} 1 \"\" \"${NAME} ${VERSION}\" \"User Commands\"\n")
string(APPEND page ".SH NAME\n${roff_name} \\- ${SUMMARY}\n")

# SYNOPSIS: the usage line; DESCRIPTION: the rest of the help.
string(REGEX MATCH "^Usage: ([^\n]*)" usage "${main_help}")
set(usage "${CMAKE_MATCH_1}")
string(REGEX REPLACE "^Usage: [^\n]*\n*" "" body "${main_help}")
roff_lines(usage_roff "${usage}")
roff_lines(body_roff "${body}")
string(APPEND page ".SH SYNOPSIS\n${usage_roff}.SH DESCRIPTION\n${body_roff}")

if(SUBCOMMANDS)
  # The commands are the lines "  NAME  text" under "Commands:".
  string(REGEX MATCH "Commands:\n(  [^\n]*\n?)+" listing "${main_help}")
  string(REGEX MATCHALL "\n  [a-z][a-z0-9-]*  " names "${listing}")
  if(names STREQUAL "")
    message(FATAL_ERROR "'${NAME} --help' lists no commands under 'Commands:'")
  endif()
  string(APPEND page ".SH COMMANDS\n")
  foreach(name IN LISTS names)
    string(STRIP "${name}" name)
    help_of(command_help ${name})
    roff_lines(command_roff "${command_help}")
    string(APPEND page ".SS \"${roff_name} ${name}\"\n${command_roff}")
  endforeach()
endif()

if(EXTRA)
  file(READ "${EXTRA}" extra)
  string(APPEND page "${extra}")
endif()
file(WRITE "${OUTPUT}" "${page}")
