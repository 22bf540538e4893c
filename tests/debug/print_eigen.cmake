# Runs gdb in batch mode on eigen_printers_program with scripts/gdb/rl_printers.py loaded, and
# checks that every line of print_eigen.expected appears in what it prints.
#   cmake -DGDB=... -DPROGRAM=... -DPRINTERS=... -DCOMMANDS=... -DEXPECTED=... -P print_eigen.cmake
execute_process(
  COMMAND ${GDB} -batch -nx -iex "set debuginfod enabled off" -ex "source ${PRINTERS}"
          -x ${COMMANDS} ${PROGRAM}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 100)
set(all "${out}${err}")

# Where the debugger may not trace processes (containers without ptrace), or has no Python, there
# is nothing to check.
if(NOT all MATCHES "Breakpoint 1, " AND all MATCHES "ptrace|Operation not permitted")
  message(STATUS "gdb cannot run the program here (no ptrace): skipped\n${all}")
  return()
endif()
if(all MATCHES "Python scripting is not supported")
  message(STATUS "gdb cannot run the program here with the printers (no Python): skipped")
  return()
endif()

file(STRINGS ${EXPECTED} expected)
set(missing "")
foreach(line IN LISTS expected)
  if(line STREQUAL "" OR line MATCHES "^#")
    continue()
  endif()
  string(FIND "${all}" "${line}" at)
  if(at EQUAL -1)
    string(APPEND missing "  ${line}\n")
  endif()
endforeach()
if(all MATCHES "Python Exception|Traceback")
  string(APPEND missing "  (no Python error)\n")
endif()
if(missing)
  message(FATAL_ERROR "gdb printed:\n${all}\nbut not:\n${missing}")
endif()
message(STATUS "${out}")
