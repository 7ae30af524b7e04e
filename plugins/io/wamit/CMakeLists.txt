hydra_add_plugin(io wamit SOURCES wamit.cpp TESTS test_wamit.cpp)
