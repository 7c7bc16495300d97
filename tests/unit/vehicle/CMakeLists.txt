# Unit tests of libcore/vehicle against independent references (momentum theory, hand
# calculations, finite differences, symmetry, published trends).
add_executable(helix_test_vehicle
  vehicle_file_test.cpp model_test.cpp derivatives_test.cpp linearize_test.cpp
  table_test.cpp atmosphere_test.cpp flight_condition_test.cpp)
target_link_libraries(helix_test_vehicle PRIVATE helix_vehicle helix_test_trim GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_vehicle PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data")
gtest_discover_tests(helix_test_vehicle DISCOVERY_TIMEOUT 60)
