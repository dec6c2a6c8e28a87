# Installs the libraries, headers and program, and exports a CMake package so that another
# project can write find_package(benderlab) and link benderlab::signal and the other modules.
include(CMakePackageConfigHelpers)
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/benderlab)
install(FILES "${PROJECT_BINARY_DIR}/generated/benderlab/version.hpp"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/benderlab)
install(EXPORT benderlabTargets NAMESPACE benderlab:: DESTINATION ${config_dir})
configure_package_config_file(cmake/benderlabConfig.cmake.in
  "${PROJECT_BINARY_DIR}/benderlabConfig.cmake" INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/benderlabConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/benderlabConfig.cmake"
  "${PROJECT_BINARY_DIR}/benderlabConfigVersion.cmake" DESTINATION ${config_dir})
