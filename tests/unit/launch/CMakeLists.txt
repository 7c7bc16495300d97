# Unit tests of libcore/launch: the system file, the start order and the supervisor's decisions.
add_executable(helix_test_launch system_file_test.cpp start_order_test.cpp supervisor_test.cpp)
target_link_libraries(helix_test_launch PRIVATE helix_launch GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_launch PRIVATE
  HELIX_EXPERIMENT_SYSTEM="${PROJECT_SOURCE_DIR}/deploy/experiment/system.yaml")
gtest_discover_tests(helix_test_launch TEST_PREFIX "launch." DISCOVERY_TIMEOUT 60)
