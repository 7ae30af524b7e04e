# What `cmake --install` and cpack put where (CMakeLists.txt sets the
# folders): the executable, libhydra_core and the SDK headers, the plugins
# (hydra_add_plugin), hydra::testing with its headers, and the CMake package
# that out-of-tree plugins find (find_package(Hydra), docs/plugins.md).
include(CMakePackageConfigHelpers)

install(TARGETS hydra_core EXPORT HydraTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS hydra EXPORT HydraTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# The whole SDK directory, whatever it holds (core/include/hydra: only what
# plugins may include).
install(DIRECTORY core/include/hydra DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT devel)
install(EXPORT HydraTargets NAMESPACE hydra:: DESTINATION ${HYDRA_INSTALL_CMAKEDIR} COMPONENT devel)

if(TARGET hydra_testing)
  install(TARGETS hydra_testing EXPORT HydraTestingTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel)
  install(DIRECTORY core/testing/include/hydra DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT devel)
  # A file of its own: read (with GTest) only by a project that uses it.
  install(EXPORT HydraTestingTargets NAMESPACE hydra:: DESTINATION ${HYDRA_INSTALL_CMAKEDIR} COMPONENT devel)
endif()

configure_package_config_file(cmake/HydraConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/HydraConfig.cmake
  INSTALL_DESTINATION ${HYDRA_INSTALL_CMAKEDIR}
  PATH_VARS HYDRA_INSTALL_PLUGINDIR CMAKE_INSTALL_INCLUDEDIR)
# Plugins are refused by another ABI (hydra::kAbiVersion): a 0.1.x core
# accepts only what was built against the same minor version.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/HydraConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/HydraConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/HydraConfigVersion.cmake
              cmake/HydraPlugin.cmake
        DESTINATION ${HYDRA_INSTALL_CMAKEDIR} COMPONENT devel)
