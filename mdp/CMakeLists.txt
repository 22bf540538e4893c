rl_add_module_from_folder(mdp REGISTERS DEPS rl::core Eigen3::Eigen fmt::fmt)

# The catalogue's gridworlds are parsed from maps/*.txt, compiled in at build time.
file(GLOB rl_map_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/maps/*.txt)
list(SORT rl_map_files)
set(rl_embedded_maps ${CMAKE_CURRENT_BINARY_DIR}/embedded_map_files.cpp)
add_custom_command(OUTPUT ${rl_embedded_maps}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${rl_embedded_maps} "-DMAPS=${rl_map_files}"
    -P ${PROJECT_SOURCE_DIR}/cmake/EmbedMaps.cmake
  DEPENDS ${rl_map_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedMaps.cmake
  COMMENT "Embedding maps/*.txt"
  VERBATIM)
target_sources(rl_mdp_archive PRIVATE ${rl_embedded_maps})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps/ DESTINATION share/rl/maps FILES_MATCHING PATTERN "*.txt")
