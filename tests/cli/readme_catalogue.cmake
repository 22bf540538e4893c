# README.md's lesson catalogue must be exactly what `tour --markdown` prints from the registry.
execute_process(COMMAND ${TOUR} --markdown --color never RESULT_VARIABLE rc OUTPUT_VARIABLE expected)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tour --markdown failed (${rc})")
endif()
file(READ ${README} readme)
string(REGEX MATCH "<!-- lesson-catalogue:begin -->\n(.*)<!-- lesson-catalogue:end -->" found "${readme}")
set(actual "${CMAKE_MATCH_1}")
if(NOT actual STREQUAL expected)
  message(FATAL_ERROR "README.md's lesson catalogue is out of date. From the repository root, run\n"
    "  scripts/update-lesson-catalogue.sh ${BUILD_DIR}\n"
    "(it writes the output of `tour --markdown` between the lesson-catalogue markers), or paste "
    "this table there:\n${expected}")
endif()
