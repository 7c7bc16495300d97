# Unit tests of libcore/sim against independent references (trim kinematics, RK4, closed-form
# servo and Dryden statistics, configured noise figures).
add_executable(helix_test_sim
  trim_hold_test.cpp
  integrator_test.cpp
  actuator_test.cpp
  sensors_test.cpp
  turbulence_test.cpp
  determinism_test.cpp
  sim_config_test.cpp
  truth_test.cpp)
target_link_libraries(helix_test_sim PRIVATE helix_sim helix_test_trim GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_sim PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data"
  HELIX_SIM_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy/sim")
gtest_discover_tests(helix_test_sim TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60)
