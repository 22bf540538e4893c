# The gdb pretty-printers of scripts/gdb/rl_printers.py, checked by running gdb in batch mode on a
# tiny program. Not registered where gdb is absent.
find_program(RL_GDB gdb)
if(NOT RL_GDB)
  message(STATUS "gdb not found: debug.gdb_eigen_printers is not registered")
  return()
endif()

# The program is compiled with the debug preset's flags (-O0 -g3 -fno-var-tracking) and without
# sanitizers in every preset, so gdb sees the same variables whatever the build type (the last -O
# and -g on the command line win). It includes fmt, as the lessons do: without -fno-var-tracking
# gdb would stop before the prologue and print garbage arguments, and the test would fail.
set(presets_file ${PROJECT_SOURCE_DIR}/CMakePresets.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${presets_file})
file(READ ${presets_file} presets)
set(debug_flags "-O0 -g")
string(JSON count LENGTH "${presets}" configurePresets)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${presets}" configurePresets ${i} name)
  if(name STREQUAL "debug")
    string(JSON debug_flags GET "${presets}" configurePresets ${i} cacheVariables
           CMAKE_CXX_FLAGS_DEBUG)
  endif()
endforeach()
separate_arguments(debug_flags UNIX_COMMAND "${debug_flags}")

add_executable(eigen_printers_program eigen_printers_program.cpp)
target_link_libraries(eigen_printers_program PRIVATE Eigen3::Eigen fmt::fmt)
foreach(property COMPILE_OPTIONS LINK_OPTIONS)
  get_target_property(options eigen_printers_program ${property})
  if(options)
    list(FILTER options EXCLUDE REGEX "sanitize")
    set_target_properties(eigen_printers_program PROPERTIES ${property} "${options}")
  endif()
endforeach()
target_compile_options(eigen_printers_program PRIVATE ${debug_flags})
rl_target_warnings(eigen_printers_program)

add_test(NAME debug.gdb_eigen_printers COMMAND ${CMAKE_COMMAND} -DGDB=${RL_GDB}
  -DPROGRAM=$<TARGET_FILE:eigen_printers_program>
  -DPRINTERS=${PROJECT_SOURCE_DIR}/scripts/gdb/rl_printers.py
  -DCOMMANDS=${CMAKE_CURRENT_SOURCE_DIR}/print_eigen.gdb
  -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/print_eigen.expected
  -P ${CMAKE_CURRENT_SOURCE_DIR}/print_eigen.cmake)
set_tests_properties(debug.gdb_eigen_printers PROPERTIES TIMEOUT 120
  SKIP_REGULAR_EXPRESSION "gdb cannot run the program here")
