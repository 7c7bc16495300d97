# Unit tests of libcore/control against closed forms, numerical integration and invariants.
add_executable(helix_test_control lyapunov_test.cpp lqr_test.cpp output_feedback_test.cpp)
target_link_libraries(helix_test_control PRIVATE helix_control GTest::gtest_main helix_warnings)
gtest_discover_tests(helix_test_control DISCOVERY_TIMEOUT 60)
