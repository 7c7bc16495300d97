# Unit tests of libcore/px4 against hand-computed cases: quaternions of known rotations, frames,
# microseconds, and a steady turn's closed-form acceleration and heading rate.
add_executable(helix_test_px4 odometry_test.cpp offboard_bridge_test.cpp setpoint_test.cpp)
target_link_libraries(helix_test_px4 PRIVATE helix_px4 helix_allocation_counter GTest::gtest_main
  helix_warnings)
gtest_discover_tests(helix_test_px4 TEST_PREFIX "px4." DISCOVERY_TIMEOUT 60)
