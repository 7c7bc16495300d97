# Unit and property tests of libcore/smoother, against independent references: chained end
# poses, numerically integrated trims, way-point geometry, hand-derived closed forms.
if(NOT TARGET helix_smoother)
  return()
endif()
add_executable(helix_test_smoother
  kinematic_library_test.cpp
  turn_primitive_test.cpp
  smoother_property_test.cpp
  smoother_cases_test.cpp
  rejection_test.cpp
  allocation_test.cpp
  mission_file_test.cpp
  selection_test.cpp
  plan_result_test.cpp)
target_link_libraries(helix_test_smoother PRIVATE helix_smoother helix_allocation_counter GTest::gtest_main
  helix_warnings)
target_compile_definitions(helix_test_smoother PRIVATE
  HELIX_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/deploy/missions")
gtest_discover_tests(helix_test_smoother TEST_PREFIX "smoother." DISCOVERY_TIMEOUT 60)
