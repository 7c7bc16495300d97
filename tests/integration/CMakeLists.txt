# Integration tests: real processes over real DDS, each test on its own domain id.
add_executable(helix_dds_probe dds_probe.cpp sample_trajectory.cpp)
target_link_libraries(helix_dds_probe PRIVATE helix_dds helix_warnings)

add_executable(helix_test_integration dds_layer_test.cpp)
target_link_libraries(helix_test_integration PRIVATE helix_test_support GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_integration PRIVATE
  HELIX_CLI_PATH="$<TARGET_FILE:helix>"
  HELIX_PROBE_PATH="$<TARGET_FILE:helix_dds_probe>")
add_dependencies(helix_test_integration helix helix_dds_probe)
gtest_discover_tests(helix_test_integration DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120 LABELS integration)

add_executable(helix_test_library_server library_server_test.cpp)
target_link_libraries(helix_test_library_server PRIVATE helix_test_support GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_library_server PRIVATE
  HELIX_CLI_PATH="$<TARGET_FILE:helix>"
  HELIX_LIBRARY_SERVER_PATH="$<TARGET_FILE:helix-library-server>"
  HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(helix_test_library_server helix helix-library-server)
gtest_discover_tests(helix_test_library_server DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 LABELS integration)

add_executable(helix_path_client path_client.cpp)
target_link_libraries(helix_path_client PRIVATE helix_dds helix_plan_convert helix_warnings)

add_executable(helix_test_smoother_service smoother_service_test.cpp)
target_link_libraries(helix_test_smoother_service PRIVATE helix_test_support GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_smoother_service PRIVATE
  HELIX_CLI_PATH="$<TARGET_FILE:helix>"
  HELIX_LIBRARY_SERVER_PATH="$<TARGET_FILE:helix-library-server>"
  HELIX_SMOOTHER_PATH="$<TARGET_FILE:helix-smoother>"
  HELIX_PATH_CLIENT_PATH="$<TARGET_FILE:helix_path_client>"
  HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(helix_test_smoother_service helix helix-library-server helix-smoother helix_path_client)
gtest_discover_tests(helix_test_smoother_service DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 LABELS integration)

add_executable(helix_sim_driver sim_driver.cpp)
target_link_libraries(helix_sim_driver PRIVATE helix_dds helix_warnings)

add_executable(helix_test_sim_service sim_service_test.cpp)
target_link_libraries(helix_test_sim_service PRIVATE helix_test_support GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_sim_service PRIVATE
  HELIX_SIM_PATH="$<TARGET_FILE:helix-sim>"
  HELIX_REPLAY_PATH="$<TARGET_FILE:helix-replay>"
  HELIX_SIM_DRIVER_PATH="$<TARGET_FILE:helix_sim_driver>")
add_dependencies(helix_test_sim_service helix-sim helix-replay helix_sim_driver)
gtest_discover_tests(helix_test_sim_service DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120 LABELS integration)

# The subset of the paper's library the reference mission uses, built once (Ceres + CVODE, about
# 3 min on one core) with its gains, for the tests that plan or fly on it (fixture subset_library).
set(HELIX_SUBSET_DIR ${CMAKE_CURRENT_BINARY_DIR}/subset-library)
add_test(NAME integration.BuildSubsetLibrary
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_subset_library.sh $<TARGET_FILE:helix>
          ${PROJECT_SOURCE_DIR} ${HELIX_SUBSET_DIR})
set_tests_properties(integration.BuildSubsetLibrary PROPERTIES
  FIXTURES_SETUP subset_library TIMEOUT 900 LABELS "integration;slow")

# The reference mission planned on it in the three modes.
add_test(NAME integration.ReferenceMissionOnACeresLibrary
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reference_mission_test.sh $<TARGET_FILE:helix>
          ${PROJECT_SOURCE_DIR} ${HELIX_SUBSET_DIR}/subset.helixlib)
set_tests_properties(integration.ReferenceMissionOnACeresLibrary PROPERTIES
  FIXTURES_REQUIRED subset_library TIMEOUT 300 LABELS "integration;slow")

# The experiment's system file flown by helix launch on a short mission (domains 190-191).
add_executable(helix_test_experiment experiment_test.cpp)
target_link_libraries(helix_test_experiment PRIVATE helix_test_support helix_flight
  nlohmann_json::nlohmann_json GTest::gtest_main helix_warnings)
target_compile_definitions(helix_test_experiment PRIVATE
  HELIX_CLI_PATH="$<TARGET_FILE:helix>"
  HELIX_SERVICE_PATH="$<TARGET_FILE_DIR:helix>:$<TARGET_FILE_DIR:helix-library-server>:$<TARGET_FILE_DIR:helix-smoother>:$<TARGET_FILE_DIR:helix-sim>:$<TARGET_FILE_DIR:helix-estimator>:$<TARGET_FILE_DIR:helix-controller>"
  HELIX_SUBSET_DIR="${HELIX_SUBSET_DIR}"
  HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(helix_test_experiment helix helix-library-server helix-smoother helix-sim
  helix-estimator helix-controller)
gtest_discover_tests(helix_test_experiment DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600
  FIXTURES_REQUIRED subset_library LABELS "integration;slow")

# helix-estimator in the lock-step loop with helix-sim (domain 160).
add_executable(helix_estimator_probe estimator_probe.cpp)
target_link_libraries(helix_estimator_probe PRIVATE helix_dds helix_convert helix_evaluation
  helix_warnings)
target_compile_definitions(helix_estimator_probe PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data")

add_executable(helix_test_estimator_service estimator_service_test.cpp)
target_link_libraries(helix_test_estimator_service PRIVATE helix_test_support GTest::gtest_main
  helix_warnings)
target_compile_definitions(helix_test_estimator_service PRIVATE
  HELIX_SIM_PATH="$<TARGET_FILE:helix-sim>"
  HELIX_ESTIMATOR_PATH="$<TARGET_FILE:helix-estimator>"
  HELIX_ESTIMATOR_PROBE_PATH="$<TARGET_FILE:helix_estimator_probe>")
add_dependencies(helix_test_estimator_service helix-sim helix-estimator helix_estimator_probe)
gtest_discover_tests(helix_test_estimator_service DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300
  LABELS integration)

# helix-controller flying a plan with the whole loop as separate processes (domain 170).
add_executable(helix_controller_probe controller_probe.cpp)
target_link_libraries(helix_controller_probe PRIVATE helix_dds helix_warnings)

add_executable(helix_test_controller_service controller_service_test.cpp)
target_link_libraries(helix_test_controller_service PRIVATE helix_test_support GTest::gtest_main
  helix_warnings)
target_compile_definitions(helix_test_controller_service PRIVATE
  HELIX_CLI_PATH="$<TARGET_FILE:helix>"
  HELIX_LIBRARY_SERVER_PATH="$<TARGET_FILE:helix-library-server>"
  HELIX_SMOOTHER_PATH="$<TARGET_FILE:helix-smoother>"
  HELIX_SIM_PATH="$<TARGET_FILE:helix-sim>"
  HELIX_ESTIMATOR_PATH="$<TARGET_FILE:helix-estimator>"
  HELIX_CONTROLLER_PATH="$<TARGET_FILE:helix-controller>"
  HELIX_PATH_CLIENT_PATH="$<TARGET_FILE:helix_path_client>"
  HELIX_CONTROLLER_PROBE_PATH="$<TARGET_FILE:helix_controller_probe>"
  HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(helix_test_controller_service helix helix-library-server helix-smoother helix-sim
  helix-estimator helix-controller helix_path_client helix_controller_probe)
gtest_discover_tests(helix_test_controller_service DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 180
  LABELS integration)
# helix launch (domains 180-183; 184 is the sim test of SIGTERM before its loop): library server + smoother brought up by health, helix plan
# --remote as the job; a service killed and a SIGINT to the launcher leave no process behind.
add_executable(helix_test_launch_integration launch_test.cpp)
target_link_libraries(helix_test_launch_integration PRIVATE helix_test_support GTest::gtest_main
  helix_warnings)
target_compile_definitions(helix_test_launch_integration PRIVATE
  HELIX_CLI_PATH="$<TARGET_FILE:helix>"
  HELIX_SERVICE_PATH="$<TARGET_FILE_DIR:helix>:$<TARGET_FILE_DIR:helix-library-server>:$<TARGET_FILE_DIR:helix-smoother>"
  HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(helix_test_launch_integration helix helix-library-server helix-smoother)
gtest_discover_tests(helix_test_launch_integration DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120
  LABELS integration)
# helix record: a lock-step run recorded and exported, SIGINT and SIGKILL (domains 186-188).
add_executable(helix_test_record_service record_test.cpp)
target_link_libraries(helix_test_record_service PRIVATE helix_test_support GTest::gtest_main
  helix_warnings)
target_compile_definitions(helix_test_record_service PRIVATE
  HELIX_CLI_PATH="$<TARGET_FILE:helix>"
  HELIX_SIM_PATH="$<TARGET_FILE:helix-sim>"
  HELIX_SIM_DRIVER_PATH="$<TARGET_FILE:helix_sim_driver>")
add_dependencies(helix_test_record_service helix helix-sim helix_sim_driver)
gtest_discover_tests(helix_test_record_service DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120
  LABELS integration)
