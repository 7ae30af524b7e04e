# The finite_depth plugin: the constant-depth pulsating source around core's
# deep-water wave-term kernel (hydra/greens/deep_water_wave_term.hpp).
hydra_add_plugin(greens finite_depth SOURCES finite_depth.cpp finite_depth_kernel.cpp
                 TESTS tests/test_finite_depth.cpp)
# Benchmark (not a test): per-frequency assembly time against deep_water.
add_executable(bench_finite_depth bench/bench_finite_depth.cpp)
target_link_libraries(bench_finite_depth PRIVATE hydra::core_internal)
target_compile_definitions(bench_finite_depth PRIVATE HYDRA_PLUGIN_DIR="${HYDRA_BIN_DIR}")
add_dependencies(bench_finite_depth hydra_plugin_finite_depth hydra_plugin_deep_water)
