# hydra_add_plugin(<kind> <name> SOURCES src... [LIBRARIES lib...] [TESTS test_src...]
#                  [OUTPUT_DIRECTORY dir])
#
# Builds plugins/<kind>/<name> into libhydra_plugin_<name>.so next to the hydra
# executable (or OUTPUT_DIRECTORY), linked only against core's public SDK.
# TESTS builds test_<name>, a GoogleTest executable that loads the plugin
# through the registry (HYDRA_PLUGIN_DIR is defined for it).
function(hydra_add_plugin kind name)
  cmake_parse_arguments(P "" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES;TESTS" ${ARGN})
  if(NOT kind MATCHES "^(greens|drift|io)$")
    message(FATAL_ERROR "hydra_add_plugin: kind must be greens, drift or io, not '${kind}'")
  endif()
  set(target hydra_plugin_${name})
  set(out ${HYDRA_BIN_DIR})
  if(P_OUTPUT_DIRECTORY)
    set(out ${P_OUTPUT_DIRECTORY})
  endif()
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
  set_property(GLOBAL APPEND PROPERTY HYDRA_PLUGIN_TARGETS ${target})
  if(P_TESTS AND HYDRA_BUILD_TESTS)
    set(test test_${name})
    add_executable(${test} ${P_TESTS})
    target_link_libraries(${test} PRIVATE hydra::core GTest::gtest_main ${P_LIBRARIES})
    target_compile_definitions(${test} PRIVATE
      HYDRA_PLUGIN_DIR="${out}"
      HYDRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      HYDRA_REFERENCE_DATA="${HYDRA_REFERENCE_DATA}"
      HYDRA_BINARY_DIR="${CMAKE_BINARY_DIR}")
    add_dependencies(${test} ${target})
    gtest_discover_tests(${test} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;plugin")
  endif()
endfunction()
