# Unit tests of libcore/estimator and its evaluation against independent references: central
# differences, the closed-form trim helix, quadrature, the simulator's truth, chi^2 tables.
add_executable(helix_test_estimator
  models_test.cpp
  estimator_test.cpp
  bad_input_test.cpp
  faults_test.cpp
  allocation_test.cpp
  config_test.cpp
  consistency_test.cpp)
target_include_directories(helix_test_estimator PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(helix_test_estimator PRIVATE helix_evaluation helix_test_trim helix_allocation_counter
  GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_estimator PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data"
  HELIX_ESTIMATOR_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy/estimator")
gtest_discover_tests(helix_test_estimator TEST_PREFIX "estimator." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)
