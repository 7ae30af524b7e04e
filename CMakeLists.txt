cmake_minimum_required(VERSION 3.22)
project(HydRA VERSION 0.1.0 DESCRIPTION "Hydrodynamic Response Analysis" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HYDRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HYDRA_TSAN "Build with ThreadSanitizer (clang, LLVM libomp)" OFF)
option(HYDRA_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; with HYDRA_SANITIZE)" OFF)
option(HYDRA_BUILD_TESTS "Build the test suite" ON)
option(HYDRA_BUILD_BENCH "Build the benchmarks" ON)
option(HYDRA_BUILD_PHYSICS_TESTS "Build the physics validation tests (tests/physics)" ON)
option(HYDRA_LONG_TESTS "Build the slow mesh-convergence tests (docs/testing.md)" OFF)

# The test programs' own sources (tests/, core/testing, each plugin's tests)
# compile at -O1 in Release: they set cases up and compare numbers, while the
# computing is in hydra_core and the plugins, still at -O3. It took 25-40 %
# off their compile time, half of a fresh build's (docs/testing.md, "Build time").
set(HYDRA_TEST_COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)

# Everything (executable, core library, plugins) lands in one directory:
# the executable finds its plugins next to itself.
set(HYDRA_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${HYDRA_BIN_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${HYDRA_BIN_DIR})
set(CMAKE_BUILD_RPATH "${HYDRA_BIN_DIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN")
# The other codes' runs and published tables the tests compare with
# (tests/data/reference/README.md), given to the test executables.
set(HYDRA_REFERENCE_DATA "${PROJECT_SOURCE_DIR}/tests/data/reference")

# Installed (cmake --install, cpack): bin/hydra, lib/libhydra_core.so,
# include/hydra/, the plugins in lib/hydra/plugins (searched by the installed
# executable, relative to itself) and the CMake package in lib/cmake/Hydra
# (find_package(Hydra), docs/plugins.md). RPATHs are relative ($ORIGIN), so
# the tree can be moved (a scratch prefix, the .deb's /usr).
include(GNUInstallDirs)
set(HYDRA_INSTALL_PLUGINDIR ${CMAKE_INSTALL_LIBDIR}/hydra/plugins)
set(HYDRA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Hydra)
# $ORIGIN-relative paths between the installed folders.
file(RELATIVE_PATH HYDRA_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH HYDRA_BIN_TO_PLUGINS ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${HYDRA_INSTALL_PLUGINDIR})
file(RELATIVE_PATH HYDRA_PLUGINS_TO_LIB ${CMAKE_INSTALL_PREFIX}/${HYDRA_INSTALL_PLUGINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH HYDRA_LIB_TO_PLUGINS ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_PREFIX}/${HYDRA_INSTALL_PLUGINDIR})

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)  # GCC 12 false positive in std::string (PR 105329)
endif()
if(HYDRA_SANITIZE AND HYDRA_TSAN)
  message(FATAL_ERROR "HYDRA_SANITIZE and HYDRA_TSAN exclude each other: ThreadSanitizer cannot run with AddressSanitizer")
endif()
if((HYDRA_FUZZ OR HYDRA_TSAN) AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HYDRA_FUZZ and HYDRA_TSAN need clang (libFuzzer; LLVM libomp, whose "
                      "synchronisation ThreadSanitizer sees): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(HYDRA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HYDRA_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(HYDRA_FUZZ)
  # Coverage instrumentation for libFuzzer in every library; only the
  # harnesses link libFuzzer's main (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
# Dense complex LU and products from OpenBLAS explicitly: the generic
# libblas/liblapack alternatives may be the slow reference implementation.
set(BLA_VENDOR OpenBLAS)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
if(HYDRA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()

include(cmake/HydraPlugin.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
# What `hydra run` needs, the executable and every shipped plugin, without
# the tests and benchmarks: scripts/hydra builds this (a fresh build dir
# compiles a sixth of the targets), scripts/test everything.
get_property(hydra_runtime_plugins GLOBAL PROPERTY HYDRA_PLUGIN_TARGETS)
add_custom_target(hydra_runtime)
add_dependencies(hydra_runtime hydra ${hydra_runtime_plugins})
if(HYDRA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HYDRA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(HYDRA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/HydraInstall.cmake)
