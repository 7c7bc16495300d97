# Unit tests of libcore/primitives against independent references: the model evaluated
# directly, closed forms and published trends of trims, finite differences, re-evaluated load
# factors, the refinement rule branch by branch.
add_executable(helix_test_primitives trim_solver_test.cpp trim_trends_test.cpp
  transcription_test.cpp maneuver_test.cpp augmented_lagrangian_test.cpp refinement_test.cpp
  model_cache_test.cpp)
target_link_libraries(helix_test_primitives PRIVATE helix_primitives helix_test_trim GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_primitives PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data")
gtest_discover_tests(helix_test_primitives TEST_PREFIX "primitives." DISCOVERY_TIMEOUT 60)
