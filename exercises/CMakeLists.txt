# The workbook: one folder per exercise, exercises/NN-name/, numbered in course order.
#
#   README.md     the task, its equation, the hints
#   <name>.hpp    the function(s) to write
#   student.cpp   the stub a student fills in (a planted bug, for a find-the-bug exercise)
#   solution.cpp  the same function(s) by the toolkit
#   test.cpp      the checks, from the simplest case to the book's figure
#   run.cpp       the lesson section with the student's function in place (optional)
#   exercise.cmake (optional) sets EXERCISE_KIND (stub or bug), EXERCISE_LIBS (the toolkit
#                 libraries it needs) and EXERCISE_LESSON (the lesson body run.cpp uses)
#
# Targets of exercise NN-name:
#   exercise-NN-name-tests            the checks on student.cpp (solution.cpp with
#                                     RL_EXERCISES=solutions); ctest exercise.NN-name, label
#                                     "exercise", left out of the suite: a teacher grades with
#                                     ctest -L '^exercise$'
#   exercise-NN-name-reference-tests  the checks on solution.cpp: ctest exercise.NN-name.reference,
#                                     in the suite
#   exercise-NN-name-run              run.cpp on student.cpp
# and ctest exercise.NN-name.stub (label "exercise-stub", run by .ci/run on a clean checkout):
# every check fails on the stub with its not-implemented message, or catches the planted bug.

add_library(rl_exercise_support STATIC support/exercise.cpp)
target_include_directories(rl_exercise_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rl_exercise_support PUBLIC fmt::fmt)
rl_target_warnings(rl_exercise_support)

add_library(rl_exercise_main STATIC support/test_main.cpp)
target_link_libraries(rl_exercise_main PUBLIC rl_exercise_support rl::cli GTest::gtest)
rl_target_warnings(rl_exercise_main)

file(GLOB exercise_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]-*)
set(student_targets "")
foreach(dir ${exercise_dirs})
  if(NOT IS_DIRECTORY ${dir} OR NOT EXISTS ${dir}/test.cpp)
    continue()
  endif()
  get_filename_component(id ${dir} NAME)
  set(EXERCISE_KIND stub)
  set(EXERCISE_LIBS rl::mdp)
  set(EXERCISE_LESSON "")
  if(EXISTS ${dir}/exercise.cmake)
    include(${dir}/exercise.cmake)
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${id})
  # The stub as it was when the build was first configured, for `exercise reset`.
  if(NOT EXISTS ${out}/stub.cpp)
    file(MAKE_DIRECTORY ${out})
    file(COPY_FILE ${dir}/student.cpp ${out}/stub.cpp)
  endif()

  if(RL_EXERCISES STREQUAL "solutions")
    set(student_source ${dir}/solution.cpp)
  else()
    set(student_source ${dir}/student.cpp)
  endif()
  # Object libraries, so each source compiles once for every binary that links it.
  foreach(part student solution checks)
    if(part STREQUAL "student")
      set(src ${student_source})
    elseif(part STREQUAL "solution")
      set(src ${dir}/solution.cpp)
    else()
      set(src ${dir}/test.cpp)
    endif()
    set(lib exercise_${id}_${part})
    add_library(${lib} OBJECT ${src})
    target_link_libraries(${lib} PUBLIC rl_exercise_support ${EXERCISE_LIBS})
    rl_target_warnings(${lib})
  endforeach()
  target_link_libraries(exercise_${id}_checks PUBLIC GTest::gtest)
  rl_target_test_code(exercise_${id}_checks)  # the test suite's flags, for its PCH
  target_compile_definitions(exercise_${id}_checks PRIVATE RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The checks compile with the test suite's flags and the functions with the lessons', so their
  # precompiled standard library, Eigen, fmt (and GoogleTest) serve the workbook too.
  get_property(test_pch GLOBAL PROPERTY RL_TEST_PCH_OWNER)
  get_property(lesson_pch GLOBAL PROPERTY RL_LESSON_PCH_OWNER)
  if(RL_PCH AND test_pch AND lesson_pch)
    target_precompile_headers(exercise_${id}_checks REUSE_FROM ${test_pch})
    target_precompile_headers(exercise_${id}_student REUSE_FROM ${lesson_pch})
    target_precompile_headers(exercise_${id}_solution REUSE_FROM ${lesson_pch})
  endif()

  foreach(variant tests reference-tests)
    set(exe exercise-${id}-${variant})
    if(variant STREQUAL "tests")
      set(impl exercise_${id}_student)
    else()
      set(impl exercise_${id}_solution)
    endif()
    add_executable(${exe} $<TARGET_OBJECTS:exercise_${id}_checks> $<TARGET_OBJECTS:${impl}>)
    target_link_libraries(${exe} PRIVATE rl_exercise_main ${EXERCISE_LIBS} GTest::gtest)
    set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${out})
  endforeach()
  list(APPEND student_targets exercise-${id}-tests)

  add_test(NAME exercise.${id} COMMAND exercise-${id}-tests --color never)
  add_test(NAME exercise.${id}.reference COMMAND exercise-${id}-reference-tests --color never)
  add_test(NAME exercise.${id}.stub COMMAND exercise-${id}-tests --color never --verify ${EXERCISE_KIND})
  set_tests_properties(exercise.${id} PROPERTIES LABELS exercise TIMEOUT 300)
  set_tests_properties(exercise.${id}.reference PROPERTIES LABELS exercise-reference TIMEOUT 300)
  set_tests_properties(exercise.${id}.stub PROPERTIES LABELS exercise-stub TIMEOUT 300)

  if(EXISTS ${dir}/run.cpp)
    set(lib exercise_${id}_run)
    add_library(${lib} OBJECT ${dir}/run.cpp)
    target_link_libraries(${lib} PUBLIC rl_exercise_support rl::cli rl::text ${EXERCISE_LIBS})
    if(EXERCISE_LESSON)
      target_link_libraries(${lib} PUBLIC rl_lesson_body_${EXERCISE_LESSON})
    endif()
    set(lesson_objects "")
    if(EXERCISE_LESSON)  # an object library's objects reach only the targets that link it directly
      set(lesson_objects $<TARGET_OBJECTS:rl_lesson_body_${EXERCISE_LESSON}>)
    endif()
    rl_target_warnings(${lib})
    rl_target_test_code(${lib})
    # The lesson section on the student's function, and on the reference solution (the section
    # a passing exercise should print; the suite runs it).
    foreach(variant run reference-run)
      set(exe exercise-${id}-${variant})
      if(variant STREQUAL "run")
        set(impl exercise_${id}_student)
      else()
        set(impl exercise_${id}_solution)
      endif()
      add_executable(${exe} $<TARGET_OBJECTS:${lib}> $<TARGET_OBJECTS:${impl}> ${lesson_objects})
      target_link_libraries(${exe} PRIVATE ${lib})
      set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${out})
    endforeach()
    # The student's run is built when `exercise run` asks for it (on a stub it could only say
    # "not implemented yet").
    set_target_properties(exercise-${id}-run PROPERTIES EXCLUDE_FROM_ALL TRUE)
    add_test(NAME exercise.${id}.reference_run
      COMMAND exercise-${id}-reference-run --quick --color never --ascii)
    set_tests_properties(exercise.${id}.reference_run PROPERTIES LABELS exercise-reference
      TIMEOUT 300)
  endif()
endforeach()

# The runner: exercise list | check NAME | run NAME | hint NAME [K] | reset NAME.
add_library(rl_exercise_workbook STATIC runner/workbook.cpp)
target_include_directories(rl_exercise_workbook PUBLIC ${PROJECT_SOURCE_DIR})
rl_target_warnings(rl_exercise_workbook)
add_executable(exercise runner/exercise.cpp)
target_link_libraries(exercise PRIVATE rl_exercise_workbook rl::cli rl::text fmt::fmt)
target_compile_definitions(exercise PRIVATE RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RL_BINARY_DIR="${PROJECT_BINARY_DIR}" RL_CMAKE_COMMAND="${CMAKE_COMMAND}"
  RL_CMAKE_GENERATOR="${CMAKE_GENERATOR}")
set_target_properties(exercise PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
rl_target_warnings(exercise)
# Every exercise's checks on the student's code, for `exercise list` (which builds them all
# before it runs them).
add_custom_target(exercises DEPENDS ${student_targets})

# The workbook's README parsing, in the suite; the runner itself on the stubs, by .ci/run.
add_executable(exercise_runner_tests runner/workbook_test.cpp)
target_link_libraries(exercise_runner_tests PRIVATE rl_exercise_workbook GTest::gtest
  GTest::gtest_main)
target_compile_definitions(exercise_runner_tests PRIVATE RL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rl_target_warnings(exercise_runner_tests)
gtest_discover_tests(exercise_runner_tests)
add_test(NAME exercise.runner COMMAND ${CMAKE_COMMAND} -DEXERCISE=$<TARGET_FILE:exercise>
  -P ${CMAKE_CURRENT_SOURCE_DIR}/runner/runner_test.cmake)
set_tests_properties(exercise.runner PROPERTIES LABELS exercise-stub TIMEOUT 600 RUN_SERIAL TRUE)
