hydra_add_plugin(drift middle_field SOURCES middle_field.cpp TESTS test_middle_field.cpp)
if(HYDRA_BUILD_TESTS AND HYDRA_LONG_TESTS)
  # The three mesh-convergence cases (docs/testing.md): compiled, so
  # registered with ctest, only with this option.
  target_compile_definitions(test_middle_field PRIVATE HYDRA_LONG_TESTS=1)
endif()
