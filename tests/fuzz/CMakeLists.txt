# libFuzzer harnesses (HYDRA_FUZZ, clang): one per mesh reader and one for
# the config loader. The libraries are built with -fsanitize=fuzzer-no-link
# (top-level CMakeLists.txt); only these executables link libFuzzer's main.
# scripts/fuzz runs them; docs/testing.md ("Fuzzing") says how.
get_property(hydra_fuzz_plugins GLOBAL PROPERTY HYDRA_PLUGIN_TARGETS)
# Nor in the Green functions and drift methods (core/CMakeLists.txt says why).
foreach(numerical hydra_plugin_deep_water hydra_plugin_finite_depth hydra_plugin_near_field hydra_plugin_far_field
        hydra_plugin_middle_field)
  target_compile_options(${numerical} PRIVATE -fno-sanitize=fuzzer-no-link)
endforeach()

function(hydra_fuzz_harness name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hydra::core_internal)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE HYDRA_PLUGIN_DIR="${HYDRA_BIN_DIR}"
                             HYDRA_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data" ${ARGN})
  add_dependencies(${name} ${hydra_fuzz_plugins})
endfunction()

# NAME:FORMAT:EXTENSION: the harness, the mesh format it reads, the extension
# of the file it writes the input to.
foreach(reader gdf:gdf:gdf hams:hams_pnl:pnl nemoh:nemoh:dat stl:stl:stl gmsh:gmsh:msh)
  string(REPLACE ":" ";" fields ${reader})
  list(GET fields 0 name)
  list(GET fields 1 format)
  list(GET fields 2 extension)
  hydra_fuzz_harness(fuzz_${name} fuzz_mesh_reader.cpp
                     HYDRA_FUZZ_FORMAT="${format}" HYDRA_FUZZ_EXTENSION="${extension}")
endforeach()
hydra_fuzz_harness(fuzz_config fuzz_config.cpp)
