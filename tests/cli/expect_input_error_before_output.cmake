# A lesson checks every flag and every input file before it prints anything: each bad input below
# must exit with status 2, print nothing on stdout, and one error line on stderr (a bad flag adds
# the usage line after it).
#
# -DLESSON=<binary> -DWORK_DIR=<a scratch directory>. The lesson's --help decides which cases
# apply: --map cases only for lessons with --map, and so on.
execute_process(COMMAND ${LESSON} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${LESSON} --help exited with ${rc}\n${err}")
endif()

file(MAKE_DIRECTORY ${WORK_DIR})
set(bad_map ${WORK_DIR}/bad_map.txt)
file(WRITE ${bad_map} "name bad\ngrid\nS.x\n")  # 3:3: an unknown cell character
set(good_map ${WORK_DIR}/good_map.txt)
file(WRITE ${good_map} "name good\ngrid\nS.G\n")

# Each case is one string, its arguments separated by '|'.
set(cases "--seed|abc" "--color|purple" "--no-such-flag" "--csv|/proc/no-such-dir/x")
macro(case_if flag)
  if(help MATCHES "${flag}[ ,\n]")
    list(APPEND cases ${ARGN})
  endif()
endmacro()
case_if(--map "--map|${WORK_DIR}/no-such-map.txt" "--map|${bad_map}" "--map|${WORK_DIR}")
case_if(--state "--state|no-such-state")
case_if(--snapshots "--snapshots|12,3")
case_if(--agents "--agents|no-such-agent")
case_if(--load "--load|${WORK_DIR}/no-such-network.txt")
case_if(--save "--save|/proc/no-such-dir/network.txt")
case_if(--alpha "--alpha|-1")
if(help MATCHES "\\[LESSON\\]|LESSON ")
  list(APPEND cases "no-such-lesson")
endif()
if(help MATCHES "--problem[ ,\n]" AND help MATCHES "--map[ ,\n]")
  list(APPEND cases "--problem|cliff|--map|${good_map}")
endif()

foreach(case ${cases})
  string(REPLACE "|" ";" args "${case}")
  execute_process(COMMAND ${LESSON} --quick --color never ${args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  string(REPLACE ";" " " shown "${args}")
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "'${shown}' exited with ${rc}, expected 2\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  if(NOT out STREQUAL "")
    message(FATAL_ERROR "'${shown}' printed on stdout before failing:\n${out}\nstderr:\n${err}")
  endif()
  # One error line, and optionally the usage line.
  string(REGEX REPLACE "(^|\n)Usage: [^\n]*\n" "\\1" error_lines "${err}")
  string(REGEX MATCHALL "\n" newlines "${error_lines}")
  list(LENGTH newlines n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "'${shown}': expected one error line on stderr, got:\n${err}")
  endif()
  message(STATUS "'${shown}': ${error_lines}")
endforeach()
