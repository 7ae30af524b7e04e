# hydra::testing: the fixtures of plugin tests (docs/plugins.md), for the
# plugins of this tree and for out-of-tree plugins alike (installed with
# HydRA, exported as hydra::testing; hydra_add_plugin(... TESTS ...) links it).
# Its headers include only SDK headers; its sources may use core's internals
# (the registry, the solver).
add_library(hydra_testing SHARED
  src/plugins.cpp
  src/scratch.cpp
  src/meshes.cpp
  src/mesh_reader.cpp
  src/first_order.cpp)
add_library(hydra::testing ALIAS hydra_testing)
target_include_directories(hydra_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hydra_testing PUBLIC hydra::core GTest::gtest)
target_compile_options(hydra_testing PRIVATE ${HYDRA_TEST_COMPILE_OPTIONS})  # -O1 in Release (../../CMakeLists.txt)
# HydRA's plugin folder relative to this library's: installed, lib/ ->
# lib/hydra/plugins; in the build tree both sit in build/bin (plugins.cpp).
set_property(SOURCE src/plugins.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             HYDRA_TESTING_PLUGIN_DIR_FROM_LIB="${HYDRA_LIB_TO_PLUGINS}")
set_target_properties(hydra_testing PROPERTIES EXPORT_NAME testing INSTALL_RPATH "$ORIGIN")
# Its sources use core's own headers (the registry, the solver): core/src, not exported.
target_include_directories(hydra_testing PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/src>)
