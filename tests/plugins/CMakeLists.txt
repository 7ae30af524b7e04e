# Deliberately broken or special plugins for the loader tests, each in its
# own directory so that none of them is on the default plugin path; none is
# installed.
set(tp ${CMAKE_BINARY_DIR}/test_plugins)
hydra_add_plugin(io testabi SOURCES abi_mismatch/abi_mismatch.cpp OUTPUT_DIRECTORY ${tp}/abi_mismatch NO_INSTALL)
hydra_add_plugin(io testalign SOURCES align_mismatch/align_mismatch.cpp OUTPUT_DIRECTORY ${tp}/align_mismatch NO_INSTALL)
target_compile_definitions(hydra_plugin_testalign PRIVATE EIGEN_MAX_ALIGN_BYTES=64)
hydra_add_plugin(io duplicate_csv SOURCES duplicate/duplicate.cpp OUTPUT_DIRECTORY ${tp}/duplicate NO_INSTALL)
hydra_add_plugin(io role_clash SOURCES role_clash/role_clash.cpp OUTPUT_DIRECTORY ${tp}/role_clash NO_INSTALL)
hydra_add_plugin(io multi SOURCES multi/multi.cpp OUTPUT_DIRECTORY ${tp}/multi NO_INSTALL)
hydra_add_plugin(drift fixture SOURCES fixture/fixture.cpp OUTPUT_DIRECTORY ${tp}/fixture NO_INSTALL)
hydra_add_plugin(drift faulty SOURCES faulty/faulty.cpp OUTPUT_DIRECTORY ${tp}/faulty NO_INSTALL)
# A shared library with the plugin file name but none of the entry points.
add_library(hydra_plugin_noentry MODULE no_entry/no_entry.cpp)
set_target_properties(hydra_plugin_noentry PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${tp}/no_entry)
add_custom_target(hydra_test_plugins DEPENDS hydra_plugin_testabi hydra_plugin_testalign hydra_plugin_duplicate_csv
                  hydra_plugin_role_clash hydra_plugin_multi hydra_plugin_fixture hydra_plugin_faulty
                  hydra_plugin_noentry)
