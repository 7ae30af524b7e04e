# An out-of-tree HydRA plugin: copy this folder anywhere, then
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<HydRA's install prefix>
#   cmake --build build && ctest --test-dir build
#   <prefix>/bin/hydra plugins --plugin-path build        # lists double_body
#   <prefix>/bin/hydra run hemisphere_double_body.yaml    # plugins.paths: [build]
# (docs/plugins.md, "Out-of-tree plugins").
cmake_minimum_required(VERSION 3.22)
project(hydra_plugin_template LANGUAGES CXX)

find_package(Hydra REQUIRED)
enable_testing()

# libhydra_plugin_double_body.so in build/, and test_double_body (GoogleTest,
# hydra::testing) registered with ctest.
hydra_add_plugin(greens double_body SOURCES double_body.cpp TESTS test_double_body.cpp)
