# The runner on a clean checkout, where every student.cpp is the stub: run by .ci/run with the
# stub checks (label exercise-stub), since a student's own work changes what it prints.
#   cmake -DEXERCISE=<the runner> -P runner_test.cmake
function(expect what want_rc regex)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    INPUT_FILE ${CMAKE_CURRENT_LIST_DIR}/no.txt)
  if(NOT rc EQUAL want_rc OR NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "${what}: exit status ${rc} (wanted ${want_rc}), output should match "
      "'${regex}':\n${out}${err}")
  endif()
  message(STATUS "${what}: ok")
endfunction()

expect("list" 0 "01-sample-average +The sample average and .*not started.*0 of [0-9]+ passed"
  ${EXERCISE} list --color never)
expect("check on a stub" 1
  "sample_average_update is not implemented yet \\(exercises/01-sample-average/student.cpp\\).*7 of 7 checks fail.*hint 1 of 3: Both functions"
  ${EXERCISE} check 01 --color never)
expect("check by name, in ASCII" 1 "\\.\\.\\. epsilon_greedy is not implemented yet.*7 of 7 checks fail"
  ${EXERCISE} check sample-average --color never --ascii)
expect("hint K" 0 "hint 2 of 3: Decide whether to explore" ${EXERCISE} hint 1 2 --color never)
expect("the next hint" 0 "hint 3 of 3: .*That was the last hint" ${EXERCISE} hint 01 --color never)
expect("run before it passes" 1 "01-sample-average does not pass yet \\(7 of 7 checks fail\\)"
  ${EXERCISE} run 01 --color never)
expect("reset, answered no" 0 "Your code in it is lost. \\[y/N\\] Nothing changed"
  ${EXERCISE} reset 01 --color never)
expect("an unknown exercise" 2 "no exercise 'nosuch'; allowed: 01-sample-average, "
  ${EXERCISE} check nosuch)
expect("an unknown command" 2 "no command 'grade'; allowed: list, check, run, hint, reset"
  ${EXERCISE} grade 01)
expect("no command" 2 "A subcommand is required" ${EXERCISE})
expect("a hint out of range" 2 "hint 9 of 01-sample-average: allowed: 1 .. 3" ${EXERCISE} hint 01 9)
expect("a bad flag" 2 "--color" ${EXERCISE} list --color sometimes)
