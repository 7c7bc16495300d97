# Unit tests of the recording (services/record: MCAP, its IDL schemas) and of the CDR bytes it stores
# (helix_dds/cdr.hpp): round trips, the documented byte layout, truncated and corrupt tails, bad
# headers.
add_executable(helix_test_record recording_format_test.cpp cdr_test.cpp recording_export_test.cpp
  idl_schema_test.cpp foxglove_channels_test.cpp)
target_link_libraries(helix_test_record PRIVATE helix_recorder GTest::gtest_main
  helix_warnings)
gtest_discover_tests(helix_test_record TEST_PREFIX "record." DISCOVERY_TIMEOUT 60)
