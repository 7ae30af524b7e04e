hydra_add_plugin(io gmsh SOURCES gmsh.cpp TESTS test_gmsh.cpp)
