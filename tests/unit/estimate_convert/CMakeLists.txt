# Unit tests of services/convert/estimate_convert (the estimator's IDL <-> libcore conversions).
add_executable(helix_test_estimate_convert estimate_convert_test.cpp)
target_include_directories(helix_test_estimate_convert PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(helix_test_estimate_convert PRIVATE helix_estimate_convert helix_evaluation
  GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_estimate_convert PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data")
gtest_discover_tests(helix_test_estimate_convert TEST_PREFIX "estimate_convert." DISCOVERY_TIMEOUT 60)
