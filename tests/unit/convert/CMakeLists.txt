# Unit tests of services/convert: round trips with every field a distinct full-mantissa value,
# the derived fields against independent references (closed-form rotations, WGS-84 radii, the
# ISA table), plans checked on the IDL alone, and a mission planned from its file and from a
# path request giving the same plan bit for bit.
add_executable(helix_test_convert
  common_convert_test.cpp
  library_convert_test.cpp
  mission_convert_test.cpp
  plan_convert_test.cpp
  vehicle_convert_test.cpp
  sim_convert_test.cpp
  control_convert_test.cpp)
target_link_libraries(helix_test_convert PRIVATE helix_plan_convert helix_vehicle_convert
  helix_control_convert
  GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_convert PRIVATE
  HELIX_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/deploy/missions")
gtest_discover_tests(helix_test_convert TEST_PREFIX "convert." DISCOVERY_TIMEOUT 60)

# PX4's types on the wire: every field at the byte offset PX4's serializer writes it at.
add_executable(helix_test_px4_msgs px4_msgs_layout_test.cpp)
target_link_libraries(helix_test_px4_msgs PRIVATE helix_px4_idl helix_dds GTest::gtest_main
  helix_warnings)
gtest_discover_tests(helix_test_px4_msgs TEST_PREFIX "convert." DISCOVERY_TIMEOUT 60)
