# hydra_add_plugin(<kind> <name> SOURCES src... [LIBRARIES lib...] [TESTS test_src...]
#                  [OUTPUT_DIRECTORY dir] [NO_INSTALL])
#
# Builds libhydra_plugin_<name>.so, linked only against core's public SDK
# (hydra::core), with hidden visibility. It works in two places:
#   - in HydRA's source tree (plugins/<kind>/<name>): the library lands next
#     to the hydra executable (build/bin), where it finds its plugins, and is
#     installed into lib/hydra/plugins;
#   - out of tree, after find_package(Hydra REQUIRED) (the imported
#     hydra::core of an installed HydRA, docs/plugins.md): the library lands
#     in the calling directory's binary dir; `cmake --install` puts it into
#     lib/hydra/plugins of the project's prefix (the installed hydra's
#     default plugin folder when it is HydRA's prefix).
# OUTPUT_DIRECTORY overrides where the library is built; NO_INSTALL leaves
# it out of `cmake --install` (test-only plugins).
# TESTS builds test_<name>, a GoogleTest executable linked to hydra::testing
# (core/testing: plugins by name, meshes, scratch folders, first-order
# solutions) and gtest_main, registered with ctest (labels unit;plugin).
# HYDRA_PLUGIN_DIR is defined for it: the directory the plugin was built
# in, which hydra::testing searches before HydRA's own plugin folder.
# HYDRA_SOURCE_DIR and HYDRA_BINARY_DIR are the project's source and build
# directories. Out of tree the tests are built unless HYDRA_BUILD_TESTS is OFF.
function(hydra_add_plugin kind name)
  cmake_parse_arguments(P "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES;TESTS" ${ARGN})
  if(NOT kind MATCHES "^(greens|drift|io)$")
    message(FATAL_ERROR "hydra_add_plugin: kind must be greens, drift or io, not '${kind}'")
  endif()
  if(NOT P_SOURCES)
    message(FATAL_ERROR "hydra_add_plugin(${kind} ${name}): no SOURCES")
  endif()
  # In HydRA's own tree hydra_core is a real target; elsewhere hydra::core
  # comes from find_package(Hydra).
  if(TARGET hydra_core)
    set(in_tree TRUE)
    set(out ${HYDRA_BIN_DIR})
  elseif(TARGET hydra::core)
    set(in_tree FALSE)
    set(out ${CMAKE_CURRENT_BINARY_DIR})
  else()
    message(FATAL_ERROR "hydra_add_plugin(${kind} ${name}): hydra::core is not defined; "
                        "call find_package(Hydra REQUIRED) first (docs/plugins.md)")
  endif()
  if(P_OUTPUT_DIRECTORY)
    set(out ${P_OUTPUT_DIRECTORY})
  endif()
  set(target hydra_plugin_${name})
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE hydra::core ${P_LIBRARIES})
  # Hidden visibility: only the three hydra_plugin_* entry points are exported,
  # so two plugins never shadow each other's symbols (Boost.DLL tutorial).
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME hydra_plugin_${name}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${out})
  if(in_tree)
    set_property(GLOBAL APPEND PROPERTY HYDRA_PLUGIN_TARGETS ${target})
    # Installed into lib/hydra/plugins, finding libhydra_core in lib/.
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/${HYDRA_PLUGINS_TO_LIB}")
    if(NOT P_NO_INSTALL)
      install(TARGETS ${target} LIBRARY DESTINATION ${HYDRA_INSTALL_PLUGINDIR} COMPONENT runtime)
    endif()
  elseif(NOT P_NO_INSTALL)
    include(GNUInstallDirs)
    # The installed library keeps the path of the libhydra_core it was built against.
    set_target_properties(${target} PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hydra/plugins)
  endif()

  if(in_tree)
    set(build_tests ${HYDRA_BUILD_TESTS})
  elseif(DEFINED HYDRA_BUILD_TESTS)
    set(build_tests ${HYDRA_BUILD_TESTS})
  else()
    set(build_tests ON)
  endif()
  if(P_TESTS AND build_tests)
    if(NOT TARGET hydra::testing)
      # Out of tree: GoogleTest and hydra::testing are looked up only now.
      find_package(GTest REQUIRED)
      if(NOT EXISTS "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/HydraTestingTargets.cmake")
        message(FATAL_ERROR "hydra_add_plugin(${kind} ${name} TESTS ...): this HydRA was installed without "
                            "hydra::testing (built with HYDRA_BUILD_TESTS=OFF)")
      endif()
      include("${CMAKE_CURRENT_FUNCTION_LIST_DIR}/HydraTestingTargets.cmake")
    endif()
    include(GoogleTest)
    set(test test_${name})
    add_executable(${test} ${P_TESTS})
    if(TARGET hydra_core_internal)
      # In this tree the plugin tests may also reach core's own headers (the
      # solver, the RAOs, the mesh checks) to set up their cases; the plugin
      # itself sees the SDK only.
      target_link_libraries(${test} PRIVATE hydra_core_internal)
    endif()
    target_link_libraries(${test} PRIVATE hydra::core hydra::testing GTest::gtest_main ${P_LIBRARIES})
    # In this tree -O1 in Release (its CMakeLists.txt); out of tree empty.
    target_compile_options(${test} PRIVATE ${HYDRA_TEST_COMPILE_OPTIONS})
    target_compile_definitions(${test} PRIVATE
      HYDRA_PLUGIN_DIR="${out}"
      HYDRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      HYDRA_REFERENCE_DATA="${HYDRA_REFERENCE_DATA}"
      HYDRA_BINARY_DIR="${CMAKE_BINARY_DIR}")
    add_dependencies(${test} ${target})
    gtest_discover_tests(${test} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;plugin")
  endif()
endfunction()
