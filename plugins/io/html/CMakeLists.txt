hydra_add_plugin(io html SOURCES html.cpp TESTS test_html.cpp)
if(HYDRA_BUILD_TESTS)
  # tests/xml_check.hpp parses the page; the Chromium tests run the Debian
  # package chromium (scripts/setup), found on PATH at test time.
  target_include_directories(test_html PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
