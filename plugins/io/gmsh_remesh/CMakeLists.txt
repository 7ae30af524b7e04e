# The gmsh_remesh plugin: Gmsh's C++ API (Debian libgmsh-dev; GPL-2+, so it
# lives in this optional plugin and never in core: docs/meshing.md).
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  message(FATAL_ERROR "gmsh_remesh: Gmsh's C++ API (gmsh.h, libgmsh) not found: run scripts/setup "
                      "(it installs libgmsh-dev)")
endif()
hydra_add_plugin(io gmsh_remesh SOURCES gmsh_remesh.cpp LIBRARIES ${GMSH_LIBRARY} TESTS test_gmsh_remesh.cpp)
target_include_directories(hydra_plugin_gmsh_remesh SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
