hydra_add_plugin(io stl SOURCES stl.cpp TESTS test_stl.cpp)
