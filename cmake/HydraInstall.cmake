# What `cmake --install` and cpack put where (CMakeLists.txt sets the
# folders): the executable, libhydra_core and the SDK headers, the plugins
# (hydra_add_plugin), hydra::testing with its headers, and the CMake package
# that out-of-tree plugins find (find_package(Hydra), docs/plugins.md).
include(CMakePackageConfigHelpers)

install(TARGETS hydra_core EXPORT HydraTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS hydra EXPORT HydraTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# The default plugins of each role (core/defaults.yaml, config/defaults.hpp),
# found from bin/ as ../share/hydra/defaults.yaml.
install(FILES core/defaults.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/hydra COMPONENT runtime)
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

# cpack: a Debian package of the install tree (/usr/bin/hydra, /usr/lib/...),
# made into any folder with `cpack --config build/CPackConfig.cmake -B DIR`
# (tests/sdk/cpack.cmake). Its dependencies are the Debian -dev packages of
# what the SDK headers expose and hydra::testing links (Eigen, fmt, Boost,
# GoogleTest; OpenMP is GCC's own) and those of the libraries core and the
# plugins link (their -dev packages: the runtime libraries' names change
# between Debian releases). Named hydra-bem: Debian's package "hydra" is
# another program, with a /usr/bin/hydra of its own.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hydra-bem)
set(CPACK_PACKAGE_VENDOR "HydRA developers")
# The maintainer of the package is whoever builds it, as Debian's tools
# take it: DEBFULLNAME and DEBEMAIL from the environment (dch, dh_make), else
# the user at this host; -DHYDRA_PACKAGE_CONTACT="Name <email>" overrides.
if(DEFINED ENV{DEBEMAIL})
  set(contact "$ENV{DEBEMAIL}")
else()
  cmake_host_system_information(RESULT host QUERY FQDN)
  set(user "$ENV{USER}")
  if(user STREQUAL "")
    set(user "root")
  endif()
  set(contact "${user}@${host}")
endif()
if(DEFINED ENV{DEBFULLNAME})
  set(name "$ENV{DEBFULLNAME}")
else()
  set(name "HydRA package builder")
endif()
set(HYDRA_PACKAGE_CONTACT "${name} <${contact}>" CACHE STRING "the .deb's Maintainer: \"Name <email>\"")
set(CPACK_PACKAGE_CONTACT "${HYDRA_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "HydRA: potential-flow panel code for wave loads on floating bodies, with its plugin SDK")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libeigen3-dev (>= 3.3), libfmt-dev, libboost-dev (>= 1.74), libgtest-dev, libyaml-cpp-dev, libspdlog-dev, libopenblas-dev, libnetcdf-dev")
set(CPACK_DEBIAN_PACKAGE_CONFLICTS hydra)
include(CPack)
