# rl::text: renderers that return strings (tables, grids, charts, progress, CSV).
add_subdirectory(text)
# rl::cli: the shared lesson command line, output channel and lesson registry.
add_subdirectory(cli)

if(NOT RL_BUILD_LESSONS)
  return()
endif()

# Every lessons/*.cpp is one lesson: lesson_dp.cpp becomes the binary lesson-dp, tour.cpp the
# binary tour. Each registers itself with rl::cli::Registrar; all lesson bodies are linked into
# every binary, so tour can list and run the others in-process.
file(GLOB lesson_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rl_lesson_bodies OBJECT ${lesson_sources})
target_link_libraries(rl_lesson_bodies PUBLIC rl::cli rl::text rl::mdp rl::bandits rl::tabular
  rl::planning rl::deep)
rl_target_warnings(rl_lesson_bodies)
rl_target_pch(rl_lesson_bodies HEADERS <Eigen/Core>)

set(RL_LESSON_NAMES "")
foreach(src ${lesson_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" lesson ${stem})
  set(main ${CMAKE_CURRENT_BINARY_DIR}/main_${stem}.cpp)
  set(RL_LESSON_NAME ${lesson})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/lesson_main.cpp.in ${main} @ONLY)
  add_executable(${lesson} ${main})
  target_link_libraries(${lesson} PRIVATE rl_lesson_bodies)
  set_target_properties(${lesson} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  rl_target_warnings(${lesson})
  list(APPEND RL_LESSON_NAMES ${lesson})
  install(TARGETS ${lesson} RUNTIME DESTINATION bin)
endforeach()
# `cmake --build --preset dev` builds this target: the libraries and the lessons, no tests.
add_custom_target(lessons DEPENDS ${RL_LESSON_NAMES})
set(RL_LESSON_NAMES ${RL_LESSON_NAMES} PARENT_SCOPE)
