hydra_add_plugin(io vtk SOURCES vtk.cpp TESTS test_vtk.cpp)
if(HYDRA_BUILD_TESTS)
  # xml_check.hpp (the tests' XML parser); the run writes netcdf and wamit files too.
  target_include_directories(test_vtk PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(test_vtk hydra_plugin_primitives hydra_plugin_deep_water hydra_plugin_near_field
                   hydra_plugin_csv hydra_plugin_wamit hydra_plugin_netcdf)
endif()
