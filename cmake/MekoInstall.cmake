# Installs meko::runtime_core and meko::runtime with a CMake package (mekoConfig.cmake, version
# file, exported targets), and, when the tools are built, the meko executable (meko::meko) with the meko_bake() function.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS meko_runtime_core meko_runtime EXPORT mekoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY runtime/include/meko DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mekoTargets NAMESPACE meko:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meko)

configure_package_config_file(cmake/mekoConfig.cmake.in
  "${PROJECT_BINARY_DIR}/mekoConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meko)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/mekoConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/mekoConfig.cmake" "${PROJECT_BINARY_DIR}/mekoConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/MekoBake.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meko)
# The runtime's licence (MIT) travels with the library a game ships.
install(FILES "${PROJECT_SOURCE_DIR}/runtime/LICENSE" DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/meko)
