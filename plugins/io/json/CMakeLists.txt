find_package(nlohmann_json 3 REQUIRED)
hydra_add_plugin(io json SOURCES json.cpp LIBRARIES nlohmann_json::nlohmann_json TESTS test_json.cpp)
