hydra_add_plugin(io wamit SOURCES wamit.cpp TESTS test_wamit.cpp)
if(HYDRA_BUILD_TESTS)
  # The public WAMIT/HAMS output files next to the repository (read-only);
  # the tests that need them are skipped when the folder is absent.
  target_compile_definitions(test_wamit PRIVATE HYDRA_REFDATA="${CMAKE_SOURCE_DIR}/../shared/refdata")
endif()
