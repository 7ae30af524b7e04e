# Core and CLI tests. Plugin tests live in each plugin's folder.
add_compile_options(${HYDRA_TEST_COMPILE_OPTIONS})  # -O1 in Release (../CMakeLists.txt)
get_property(hydra_plugins GLOBAL PROPERTY HYDRA_PLUGIN_TARGETS)  # the shipped plugins
add_subdirectory(plugins)
set(hydra_test_definitions
  HYDRA_PLUGIN_DIR="${HYDRA_BIN_DIR}"
  HYDRA_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins"
  HYDRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDRA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HYDRA_REFERENCE_DATA="${HYDRA_REFERENCE_DATA}"
  HYDRA_EXE="$<TARGET_FILE:hydra>")

add_executable(test_core
  unit/test_suggest.cpp
  unit/test_mesh.cpp
  unit/test_repair.cpp
  unit/test_rankine.cpp
  unit/test_hydrostatics.cpp
  unit/test_registry.cpp
  unit/test_line_reader.cpp
  unit/test_config.cpp
  unit/test_schema.cpp
  unit/test_results.cpp
  unit/test_compare.cpp
  unit/test_svg_plot.cpp
  unit/test_linear_solve.cpp
  unit/test_parallel.cpp
  unit/test_checkpoint.cpp
  unit/test_shaping.cpp)
target_link_libraries(test_core PRIVATE hydra::core_internal hydra::testing nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_core PRIVATE ${hydra_test_definitions})
target_include_directories(test_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_core ${hydra_plugins} hydra_test_plugins)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The deep-water wave-term kernel against an independent PV quadrature (Boost.Math).
add_executable(test_deep_water_wave_term unit/greens/test_deep_water_wave_term.cpp)
target_include_directories(test_deep_water_wave_term PRIVATE ${PROJECT_SOURCE_DIR}/core/src/greens)
target_link_libraries(test_deep_water_wave_term PRIVATE hydra::core_internal Boost::headers GTest::gtest_main)
gtest_discover_tests(test_deep_water_wave_term DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(test_cli cli/test_cli.cpp cli/test_parallel_frequencies.cpp cli/test_resume.cpp)
target_link_libraries(test_cli PRIVATE hydra::core_internal hydra::testing nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE ${hydra_test_definitions})
target_include_directories(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_cli hydra ${hydra_plugins} hydra_test_plugins)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;cli")
# docs/errors.md: every bad input exits with code 2 and one line naming its file.
add_executable(test_bad_input cli/test_bad_input.cpp)
target_link_libraries(test_bad_input PRIVATE hydra::testing GTest::gtest_main)
# Each case's hang guard: 60 s, ten times that in the sanitized builds (as the
# physics tests' TIMEOUT), where the slowest case, the refusal of a generated
# 2 x 10^5-panel hull after its mesh checks, takes 6-15 s (1 s in Release).
if(HYDRA_SANITIZE OR HYDRA_TSAN)
  set(hydra_hang_seconds 600)
else()
  set(hydra_hang_seconds 60)
endif()
target_compile_definitions(test_bad_input PRIVATE ${hydra_test_definitions} HYDRA_HANG_SECONDS=${hydra_hang_seconds})
target_include_directories(test_bad_input PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_bad_input hydra ${hydra_plugins} hydra_test_plugins)
gtest_discover_tests(test_bad_input DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;cli")
if(HYDRA_BUILD_PHYSICS_TESTS)  # not run under the sanitizers: not built there either
  add_subdirectory(physics)
endif()

# The SDK boundary (docs/architecture.md): every header under
# core/include/hydra compiles alone, with the SDK's include path only (so it
# includes nothing of core/src) ...
file(GLOB_RECURSE hydra_sdk_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/core/include
     ${PROJECT_SOURCE_DIR}/core/include/hydra/*.hpp)
set(hydra_sdk_header_sources)
foreach(header IN LISTS hydra_sdk_headers)
  string(MAKE_C_IDENTIFIER ${header} stem)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/sdk_headers/${stem}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  list(APPEND hydra_sdk_header_sources ${source})
endforeach()
# A compile check, the same in every build: the sanitized ones leave it out.
if(NOT (HYDRA_SANITIZE OR HYDRA_TSAN))
  add_library(test_sdk_headers OBJECT ${hydra_sdk_header_sources})
  target_link_libraries(test_sdk_headers PRIVATE hydra::core)
endif()
# ... and the plugin ABI version changed with the last change of those headers.
add_test(NAME Sdk.AbiVersionFollowsTheHeaders COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-abi)
set_tests_properties(Sdk.AbiVersionFollowsTheHeaders PROPERTIES LABELS unit)
# docs/config.md's tables and docs/plugins/*.md are `hydra describe`'s
# markdown (scripts/docs-tables): the committed ones must be what this build prints.
add_test(NAME Docs.TablesMatchHydraDescribe
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/docs-tables --check --hydra $<TARGET_FILE:hydra>)
set_tests_properties(Docs.TablesMatchHydraDescribe PROPERTIES LABELS unit)
# HydRA installed and consumed as a package (find_package(Hydra), cpack).
add_subdirectory(sdk)
