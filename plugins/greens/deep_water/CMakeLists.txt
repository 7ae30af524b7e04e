# The deep_water plugin: panel influence coefficients around core's deep-water
# wave-term kernel (hydra/greens/deep_water_wave_term.hpp).
hydra_add_plugin(greens deep_water SOURCES deep_water.cpp TESTS test_deep_water.cpp)
