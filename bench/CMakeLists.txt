# Benchmarks (not tests): scripts/bench runs them and prints the figures
# recorded in docs/performance.md.
get_property(hydra_plugins GLOBAL PROPERTY HYDRA_PLUGIN_TARGETS)
add_executable(bench_first_order bench_first_order.cpp)
target_link_libraries(bench_first_order PRIVATE hydra::core_internal OpenMP::OpenMP_CXX BLAS::BLAS)
target_compile_definitions(bench_first_order PRIVATE HYDRA_PLUGIN_DIR="${HYDRA_BIN_DIR}")
add_dependencies(bench_first_order ${hydra_plugins})

add_executable(bench_deep_water_wave_term bench_deep_water_wave_term.cpp)
target_link_libraries(bench_deep_water_wave_term PRIVATE hydra::core_internal)

# LU, mixed precision and GMRES on the hemisphere's boundary-integral system (linear_solve.hpp).
add_executable(bench_linear_solvers bench_linear_solvers.cpp)
target_link_libraries(bench_linear_solvers PRIVATE hydra::core_internal OpenMP::OpenMP_CXX LAPACK::LAPACK BLAS::BLAS)
target_compile_definitions(bench_linear_solvers PRIVATE HYDRA_PLUGIN_DIR="${HYDRA_BIN_DIR}")
add_dependencies(bench_linear_solvers ${hydra_plugins})
add_executable(bench_parallel_frequencies bench_parallel_frequencies.cpp)
target_link_libraries(bench_parallel_frequencies PRIVATE hydra::core_internal spdlog::spdlog OpenMP::OpenMP_CXX)
target_compile_definitions(bench_parallel_frequencies PRIVATE HYDRA_PLUGIN_DIR="${HYDRA_BIN_DIR}")
add_dependencies(bench_parallel_frequencies ${hydra_plugins})
# Per-frequency assembly time of finite_depth against deep_water.
add_executable(bench_finite_depth bench_finite_depth.cpp)
target_link_libraries(bench_finite_depth PRIVATE hydra::core_internal)
target_compile_definitions(bench_finite_depth PRIVATE HYDRA_PLUGIN_DIR="${HYDRA_BIN_DIR}")
add_dependencies(bench_finite_depth hydra_plugin_finite_depth hydra_plugin_deep_water)
