# The gdb pretty-printers of scripts/gdb/rl_printers.py, checked by running gdb in batch mode on a
# tiny program. Not registered where gdb is absent.
find_program(RL_GDB gdb)
if(NOT RL_GDB)
  message(STATUS "gdb not found: debug.gdb_eigen_printers is not registered")
  return()
endif()

# The program is compiled at -O0 -g and without sanitizers in every preset, so that gdb sees the
# same variables whatever the build type (the last -O and -g on the command line win).
add_executable(eigen_printers_program eigen_printers_program.cpp)
target_link_libraries(eigen_printers_program PRIVATE Eigen3::Eigen)
foreach(property COMPILE_OPTIONS LINK_OPTIONS)
  get_target_property(options eigen_printers_program ${property})
  if(options)
    list(FILTER options EXCLUDE REGEX "sanitize")
    set_target_properties(eigen_printers_program PROPERTIES ${property} "${options}")
  endif()
endforeach()
target_compile_options(eigen_printers_program PRIVATE -O0 -g)
rl_target_warnings(eigen_printers_program)

add_test(NAME debug.gdb_eigen_printers COMMAND ${CMAKE_COMMAND} -DGDB=${RL_GDB}
  -DPROGRAM=$<TARGET_FILE:eigen_printers_program>
  -DPRINTERS=${PROJECT_SOURCE_DIR}/scripts/gdb/rl_printers.py
  -DCOMMANDS=${CMAKE_CURRENT_SOURCE_DIR}/print_eigen.gdb
  -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/print_eigen.expected
  -P ${CMAKE_CURRENT_SOURCE_DIR}/print_eigen.cmake)
set_tests_properties(debug.gdb_eigen_printers PROPERTIES TIMEOUT 120
  SKIP_REGULAR_EXPRESSION "gdb cannot run the program here")
