include(GoogleTest)

# One test binary per module folder: tests/<module>/*_test.cpp -> <module>_tests.
# TARGET and SOURCES override the binary's name and the globbed sources.
function(rl_add_test_folder folder)
  cmake_parse_arguments(ARG "" "TARGET" "DEPS;SOURCES" ${ARGN})
  if(ARG_SOURCES)
    set(sources ${ARG_SOURCES})
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  endif()
  if(NOT sources)
    return()
  endif()
  if(ARG_TARGET)
    set(target ${ARG_TARGET})
  else()
    string(REPLACE "/" "_" target ${folder})
    set(target ${target}_tests)
  endif()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${target} PRIVATE RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rl_target_warnings(${target})
  rl_target_test_code(${target})
  # Every test binary has the same flags, so the first one's PCH (GoogleTest, gmock, Eigen, fmt
  # and the standard headers) serves them all.
  if(RL_PCH)
    get_property(pch_owner GLOBAL PROPERTY RL_TEST_PCH_OWNER)
    if(pch_owner)
      target_precompile_headers(${target} REUSE_FROM ${pch_owner})
    else()
      rl_target_pch(${target} HEADERS <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core>)
      set_property(GLOBAL PROPERTY RL_TEST_PCH_OWNER ${target})
    endif()
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300)
endfunction()

rl_add_test_folder(mdp DEPS rl::mdp)
rl_add_test_folder(bandits DEPS rl::bandits)
rl_add_test_folder(tabular DEPS rl::tabular)
rl_add_test_folder(planning DEPS rl::planning)
rl_add_test_folder(pomdp DEPS rl::pomdp)
rl_add_test_folder(deep DEPS rl::deep)
rl_add_test_folder(text DEPS rl::text)
rl_add_test_folder(cli DEPS rl::cli)
# The gdb pretty-printers (scripts/gdb), on a tiny program run in batch gdb.
add_subdirectory(debug)
# Tests of lesson bodies: tests/lessons/lesson_x_test.cpp is the binary lesson_x_tests and links
# lesson_x's body only, so a change to one lesson relinks one test binary. The tour's tests (and
# any file not named after a lesson) link every body: the tour lists and runs them all.
if(RL_BUILD_LESSONS)
  file(GLOB lesson_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lessons/*_test.cpp)
  foreach(src ${lesson_tests})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "_test$" "" stem ${name})
    if(TARGET rl_lesson_body_${stem} AND NOT stem STREQUAL "tour")
      set(bodies rl_lesson_body_${stem})
    else()
      set(bodies ${RL_LESSON_BODIES})
    endif()
    rl_add_test_folder(lessons TARGET ${stem}_tests SOURCES ${src} DEPS ${bodies})
  endforeach()
endif()

# Every lesson runs in the suite with --quick (and once more in plain ASCII without colour).
if(RL_BUILD_LESSONS)
  foreach(lesson ${RL_LESSON_NAMES})
    add_test(NAME smoke.${lesson} COMMAND ${lesson} --quick --color never)
    add_test(NAME smoke.${lesson}.ascii COMMAND ${lesson} --quick --ascii --color never --seed 7)
    set_tests_properties(smoke.${lesson} smoke.${lesson}.ascii PROPERTIES TIMEOUT 120)
    # Bad flags and input files: exit status 2, one line on stderr, nothing printed before it.
    add_test(NAME cli.input_error_before_output.${lesson} COMMAND ${CMAKE_COMMAND}
      -DLESSON=$<TARGET_FILE:${lesson}> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/input_errors/${lesson}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_input_error_before_output.cmake)
    set_tests_properties(cli.input_error_before_output.${lesson} PROPERTIES TIMEOUT 600)
  endforeach()
  # Every demo through `tour --full`, and one through `tour LESSON` (the short walk is checked in
  # tests/lessons/tour_test.cpp).
  add_test(NAME smoke.tour.full COMMAND tour --full --quick --color never)
  add_test(NAME smoke.tour.one_lesson COMMAND tour lesson-dp --color never)
  set_tests_properties(smoke.tour.full PROPERTIES TIMEOUT 300)
  add_test(NAME cli.bad_flag_exits_2 COMMAND ${CMAKE_COMMAND} -DLESSON=$<TARGET_FILE:tour>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_usage_error.cmake)
  # A whole game of tic-tac-toe against the alpha-beta bot, moves read from stdin.
  add_test(NAME play.lesson-minimax COMMAND sh -c
    "printf '4\\n0\\n2\\n' | $<TARGET_FILE:lesson-minimax> --play --ascii --color never")
  # README.md's lesson catalogue is checked by its own target, not by the suite, so that a new
  # lessons/lesson_x.cpp passes the tests before the catalogue is regenerated:
  #   cmake --build build/dev --target check-readme-catalogue
  add_custom_target(check-readme-catalogue COMMAND ${CMAKE_COMMAND} -DTOUR=$<TARGET_FILE:tour>
    -DREADME=${PROJECT_SOURCE_DIR}/README.md -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_catalogue.cmake DEPENDS tour VERBATIM)
  # --csv DIR writes the value and policy grids, the raw curve beside the smoothed one, one row
  # per run.
  add_test(NAME cli.csv_files.lesson-dp COMMAND ${CMAKE_COMMAND} -DLESSON=$<TARGET_FILE:lesson-dp>
    -DDIR=${CMAKE_CURRENT_BINARY_DIR}/csv_files/lesson-dp
    "-DCHECKS=v.csv=row,col,state,value|v-k-for-k-1.csv=row,col,state,value|pi-all-optimal-actions.csv=row,col,state,up,down,left,right,arrows"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/lesson_csv_files.cmake)
  add_test(NAME cli.csv_files.lesson-control COMMAND ${CMAKE_COMMAND}
    -DLESSON=$<TARGET_FILE:lesson-control> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/csv_files/lesson-control
    "-DCHECKS=figure-6-4-each-run.csv=method,run,mean sum of rewards,mean of the last 100,greedy path reaches G,greedy path steps,greedy path return|figure-6-4-sum-of-rewards-during-episode-mean-over-runs-smoothed-over-10-episodes.csv=x,SARSA,SARSA (smoothed),Q-learning,Q-learning (smoothed),Expected SARSA,Expected SARSA (smoothed)|max-a-q-s-a-after-170-episodes.csv=row,col,state,value|the-greedy-path.csv=row,col,state,up,down,left,right,arrows"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/lesson_csv_files.cmake)
endif()

# `cmake --install` into a temporary prefix, then build the student projects of tests/install
# against it: an agent, a learner, an environment and a lesson of one's own, and the workbook's
# project template (exercises/template).
if(NOT RL_SANITIZE)
  add_test(NAME install.student_projects COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DCTEST=${CMAKE_CTEST_COMMAND}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
  set_tests_properties(install.student_projects PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
