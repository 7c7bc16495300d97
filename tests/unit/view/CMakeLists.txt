# Unit tests of helix-view's model (services/view): the JSON events against the samples given,
# the flown path and series thinned by the documented rule and bounded, and the event stream's
# snapshot-then-events hand-over to a page.
add_executable(helix_test_view view_model_test.cpp event_stream_test.cpp)
target_link_libraries(helix_test_view PRIVATE helix_view_model nlohmann_json::nlohmann_json
  GTest::gtest_main helix_warnings)
gtest_discover_tests(helix_test_view TEST_PREFIX "view." DISCOVERY_TIMEOUT 60)
