# Properties of the test suite itself, read back from CTest: the LIGGGHTS runs of the
# plugin and verification tests share work folders and must run one at a time. Only
# where those runs exist (not in the sanitizer build, FDEM_BUILD_PLUGIN=OFF).
if(TARGET liggghts_fdem)
  add_executable(test_suite_properties test_suite_properties.cpp)
  target_link_libraries(test_suite_properties PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(test_suite_properties PRIVATE
    FDEM_CTEST="${CMAKE_CTEST_COMMAND}" FDEM_BUILD_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(test_suite_properties DISCOVERY_TIMEOUT 30)
endif()
