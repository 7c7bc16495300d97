# Unit tests of libcore/quantization: the common-point timing in closed form, and the continuous
# turn and climb against their compatibilized plans on a small library solved here.
add_executable(helix_test_quantization quantization_price_test.cpp)
target_link_libraries(helix_test_quantization PRIVATE helix_quantization helix_builder helix_test_trim
  GTest::gtest_main helix_warnings)
target_include_directories(helix_test_quantization PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/primitives)
target_compile_definitions(helix_test_quantization PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data")
gtest_discover_tests(helix_test_quantization TEST_PREFIX "quantization." DISCOVERY_TIMEOUT 60)
