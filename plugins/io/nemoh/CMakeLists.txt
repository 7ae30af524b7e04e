hydra_add_plugin(io nemoh SOURCES nemoh.cpp TESTS test_nemoh.cpp)
