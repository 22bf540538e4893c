# Installs every module library, its headers and a CMake package config, so a project elsewhere can
#   find_package(RLToolkit REQUIRED)   and   target_link_libraries(app PRIVATE rl::tabular)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(rl_targets GLOBAL PROPERTY RL_INSTALLED_TARGETS)
install(TARGETS ${rl_targets} EXPORT RLToolkitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/rl_lessons
  INCLUDES DESTINATION include/rl)
install(EXPORT RLToolkitTargets NAMESPACE rl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RLToolkit)

configure_package_config_file(cmake/RLToolkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/RLToolkitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RLToolkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/RLToolkitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/RLToolkitConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/RLToolkitConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RLToolkit)
