# The finite_depth plugin: the constant-depth pulsating source around core's
# deep-water wave-term kernel (hydra/greens/deep_water_wave_term.hpp).
# Its benchmark against deep_water is bench/bench_finite_depth.cpp.
hydra_add_plugin(greens finite_depth SOURCES finite_depth.cpp finite_depth_kernel.cpp TESTS test_finite_depth.cpp)
