# Unit tests of libcore/crosscheck: IPOPT through the adapter on a problem with a closed-form
# solution, then IPOPT and the augmented Lagrangian on the same small maneuver.
add_executable(helix_test_crosscheck ipopt_grid_solver_test.cpp)
target_link_libraries(helix_test_crosscheck PRIVATE helix_crosscheck helix_test_trim GTest::gtest_main
  helix_warnings)
target_include_directories(helix_test_crosscheck PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/primitives)
target_compile_definitions(helix_test_crosscheck PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data")
gtest_discover_tests(helix_test_crosscheck TEST_PREFIX "crosscheck." DISCOVERY_TIMEOUT 60)
