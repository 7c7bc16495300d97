# Unit tests of libcore/control against closed forms, numerical integration, brute force,
# invariants and closed-loop flights of the simulator.
add_executable(helix_test_control lyapunov_test.cpp lqr_test.cpp output_feedback_test.cpp
  closest_point_test.cpp gain_design_test.cpp tracking_controller_test.cpp lock_step_test.cpp)
target_link_libraries(helix_test_control PRIVATE helix_control helix_flight helix_primitives helix_sim
  helix_allocation_counter GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_control PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data")
gtest_discover_tests(helix_test_control TEST_PREFIX "control." DISCOVERY_TIMEOUT 60)
