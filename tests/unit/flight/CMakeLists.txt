# Unit tests of libcore/flight: the figures of section IV-C against hand-computed flights, the
# flight CSV round trip and its refusals.
add_executable(helix_test_flight flight_metrics_test.cpp flight_csv_test.cpp
  paper_criteria_test.cpp nelder_mead_test.cpp)
target_link_libraries(helix_test_flight PRIVATE helix_flight GTest::gtest_main helix_warnings)
gtest_discover_tests(helix_test_flight TEST_PREFIX "flight." DISCOVERY_TIMEOUT 60)
