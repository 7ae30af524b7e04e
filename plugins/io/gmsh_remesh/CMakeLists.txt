# The gmsh_remesh plugin: Gmsh's C++ API (Debian libgmsh-dev; GPL-2+, so it
# lives in this optional plugin and never in core: docs/meshing.md), and
# CGAL 5.5's Polygon Mesh Processing (Debian libcgal-dev; GPL-3+ parts) for
# its conditioning pass, in condition.cpp alone.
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
hydra_add_plugin(io gmsh_remesh SOURCES gmsh_remesh.cpp condition.cpp LIBRARIES ${GMSH_LIBRARY} CGAL::CGAL
                 TESTS test_gmsh_remesh.cpp)
target_include_directories(hydra_plugin_gmsh_remesh SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
