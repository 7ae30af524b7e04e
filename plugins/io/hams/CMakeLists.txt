hydra_add_plugin(io hams SOURCES hams.cpp TESTS test_hams.cpp)
