# The gmsh_remesh plugin: Gmsh's C++ API (Debian libgmsh-dev; GPL-2+, so it
# lives in this optional plugin and never in core: docs/meshing.md), and
# CGAL 5.5's Polygon Mesh Processing (Debian libcgal-dev; GPL-3+ parts) for
# its conditioning pass, in condition.cpp alone. Two libraries: the plugin
# (gmsh_remesh.cpp: its description and parameters, no Gmsh) and its engine
# (engine.cpp, condition.cpp: Gmsh and CGAL), which the plugin loads from its
# own directory on the first remesh (engine.hpp).
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  message(FATAL_ERROR "gmsh_remesh: Gmsh's C++ API (gmsh.h, libgmsh) not found: run scripts/setup "
                      "(it installs libgmsh-dev)")
endif()
find_package(CGAL 5.5 CONFIG QUIET)
if(NOT CGAL_FOUND)
  message(FATAL_ERROR "gmsh_remesh: CGAL (5.5 or later, CGAL/Surface_mesh.h) not found: run scripts/setup "
                      "(it installs libcgal-dev)")
endif()
hydra_add_plugin(io gmsh_remesh SOURCES gmsh_remesh.cpp TESTS test_gmsh_remesh.cpp)

add_library(hydra_gmsh_remesh_engine MODULE engine.cpp condition.cpp)
target_link_libraries(hydra_gmsh_remesh_engine PRIVATE hydra::core ${GMSH_LIBRARY} CGAL::CGAL)
target_include_directories(hydra_gmsh_remesh_engine SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
set_target_properties(hydra_gmsh_remesh_engine PROPERTIES
  PREFIX "lib"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${HYDRA_BIN_DIR}
  INSTALL_RPATH "$ORIGIN/${HYDRA_PLUGINS_TO_LIB}")
install(TARGETS hydra_gmsh_remesh_engine LIBRARY DESTINATION ${HYDRA_INSTALL_PLUGINDIR} COMPONENT runtime)
# The plugin loads the engine at run time: built with it, for every target that loads the plugin.
add_dependencies(hydra_plugin_gmsh_remesh hydra_gmsh_remesh_engine)
