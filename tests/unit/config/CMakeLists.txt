# Unit tests of libcore/config: the shared YAML field mechanics and their exact messages, the
# atomic writes and bounded reads.
add_executable(helix_test_config yaml_fields_test.cpp atomic_file_test.cpp)
target_link_libraries(helix_test_config PRIVATE helix_config GTest::gtest_main helix_warnings)
gtest_discover_tests(helix_test_config TEST_PREFIX "config.")
