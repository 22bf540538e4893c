# Installs the toolkit into a fresh prefix, then builds each student project of tests/install
# against it, as a student would (find_package(RLToolkit)), and runs what it built:
#   consumer     a program that builds an MDP
#   agent        a bandit agent of one's own, run next to the built-in UCB1
#   environment  a problem registered in the catalogue from its own file, solved by value iteration
#   lesson       a lesson of one's own with the shared flags
#   learner      a TD learner registered by name, picked by the installed lesson-control body
#   template     exercises/template, the project a student copies to start their own
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix}
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()

function(build_project name)
  set(source ${SOURCE_DIR}/tests/install/${name})
  if(ARGC GREATER 1)
    set(source ${ARGV1})
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${source}
    -B ${WORK_DIR}/${name} -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring ${source} against the installed toolkit failed (${rc})")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/${name} RESULT_VARIABLE rc
    OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building ${source} failed (${rc}):\n${log}")
  endif()
endfunction()

# expect(<what> <want_rc> <regex> COMMAND ...): runs the command, checks its status and output.
function(expect what want_rc regex)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL want_rc OR NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "${what}: exit status ${rc} (wanted ${want_rc}), output should match "
      "'${regex}':\n${out}${err}")
  endif()
  message(STATUS "${what}: ok")
endfunction()

build_project(consumer)
expect("consumer" 0 "v\\(A\\) = 0.5" ${WORK_DIR}/consumer/consumer)

build_project(agent)
expect("agent" 0 "UCB1: regret .*UCB1-Tuned: regret" ${WORK_DIR}/agent/student-agent)

build_project(environment)
expect("environment" 0 "corridor listed: yes; v\\* = -3 -2 -1 0"
  ${WORK_DIR}/environment/student-environment)

build_project(lesson)
expect("lesson" 0 "gamma +terms +sum +r / \\(1 - gamma\\).*0.99"
  ${WORK_DIR}/lesson/lesson-geometric --color never --ascii)
expect("lesson, a bad flag" 2 "--reward" ${WORK_DIR}/lesson/lesson-geometric --reward 1000)

build_project(learner)
expect("learner, in --method" 0 "tree-backup" ${WORK_DIR}/learner/my-lesson-control --help)
expect("learner, on a map" 0 "Tree Backup on cliff walking.*Q\\(S,A\\) <- "
  ${WORK_DIR}/learner/my-lesson-control --quick --color never --runs 2 --episodes 30
  --map ${prefix}/share/rl/maps/cliff_walking.txt --method tree-backup)
expect("learner, an unknown one" 2 "allowed: sarsa, .*tree-backup"
  ${WORK_DIR}/learner/my-lesson-control --method tree-backupp)

build_project(template ${SOURCE_DIR}/exercises/template)
expect("template, its test" 0 "100% tests passed" ${CTEST} --test-dir ${WORK_DIR}/template)
expect("template, its program" 0 "eps_t-greedy c=0.5 d=0.5 +[0-9.]+ +[0-9]+%" ${WORK_DIR}/template/my-agent)
