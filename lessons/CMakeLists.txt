# rl::text: renderers that return strings (tables, grids, charts, progress, CSV).
add_subdirectory(text)
# rl::cli: the shared lesson command line, output channel and lesson registry.
add_subdirectory(cli)

if(NOT RL_BUILD_LESSONS)
  return()
endif()

# Every lessons/*.cpp is one lesson: lesson_dp.cpp becomes the binary lesson-dp, tour.cpp the
# binary tour. Each registers itself with rl::cli::Registrar. A lesson binary links its own body
# only (small, fast links); tour links every body, so it can list and run the others in-process.
file(GLOB lesson_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

set(RL_LESSON_NAMES "")
set(RL_LESSON_BODIES "")
set(pch_owner "")
foreach(src ${lesson_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" lesson ${stem})
  # The body: an object library, so its Registrar is always linked in.
  set(body rl_lesson_body_${stem})
  add_library(${body} OBJECT ${src})
  target_link_libraries(${body} PUBLIC rl::cli rl::text rl::mdp rl::bandits rl::tabular rl::pomdp
    rl::planning rl::deep)
  rl_target_warnings(${body})
  if(RL_PCH)  # the bodies share their flags, so one PCH serves them all
    if(pch_owner)
      target_precompile_headers(${body} REUSE_FROM ${pch_owner})
    else()
      rl_target_pch(${body} HEADERS <Eigen/Core>)
      set(pch_owner ${body})
      set_property(GLOBAL PROPERTY RL_LESSON_PCH_OWNER ${body})  # the workbook reuses it too
    endif()
  endif()
  list(APPEND RL_LESSON_BODIES ${body})
  if(NOT stem STREQUAL "tour")
    list(APPEND RL_LESSON_NAMES ${lesson})
    # Installed as rl::lesson_<name>: a project that links it and adds its own learner, agent or
    # problem gets the lesson with those registered too (see tests/install/learner).
    target_include_directories(${body} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
      $<INSTALL_INTERFACE:include/rl>)
    set_target_properties(${body} PROPERTIES EXPORT_NAME ${stem})
    set_property(GLOBAL APPEND PROPERTY RL_INSTALLED_TARGETS ${body})
  endif()
endforeach()

foreach(src ${lesson_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" lesson ${stem})
  set(main ${CMAKE_CURRENT_BINARY_DIR}/main_${stem}.cpp)
  set(RL_LESSON_NAME ${lesson})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/lesson_main.cpp.in ${main} @ONLY)
  add_executable(${lesson} ${main})
  if(stem STREQUAL "tour")
    target_link_libraries(${lesson} PRIVATE ${RL_LESSON_BODIES})
  else()
    target_link_libraries(${lesson} PRIVATE rl_lesson_body_${stem})
  endif()
  set_target_properties(${lesson} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  rl_target_warnings(${lesson})
  install(TARGETS ${lesson} RUNTIME DESTINATION bin)
endforeach()
list(PREPEND RL_LESSON_NAMES tour)
# `cmake --build --preset dev` builds this target: the libraries and the lessons, no tests.
add_custom_target(lessons DEPENDS ${RL_LESSON_NAMES})
set(RL_LESSON_NAMES ${RL_LESSON_NAMES} PARENT_SCOPE)
set(RL_LESSON_BODIES ${RL_LESSON_BODIES} PARENT_SCOPE)
