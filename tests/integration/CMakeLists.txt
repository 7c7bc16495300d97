# Integration tests: real processes over real DDS, each test on its own domain id.
add_executable(helix_dds_probe dds_probe.cpp sample_trajectory.cpp)
target_link_libraries(helix_dds_probe PRIVATE helix_dds helix_warnings)
add_executable(helix_path_client path_client.cpp)
target_link_libraries(helix_path_client PRIVATE helix_dds helix_plan_convert helix_warnings)
add_executable(helix_sim_driver sim_driver.cpp)
target_link_libraries(helix_sim_driver PRIVATE helix_dds helix_warnings)
add_executable(helix_estimator_probe estimator_probe.cpp)
target_link_libraries(helix_estimator_probe PRIVATE helix_dds helix_convert helix_evaluation
  helix_warnings)
target_compile_definitions(helix_estimator_probe PRIVATE
  HELIX_VEHICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/libcore/vehicle/data")
add_executable(helix_controller_probe controller_probe.cpp)
target_link_libraries(helix_controller_probe PRIVATE helix_dds helix_warnings)
add_executable(helix_loop_latency_probe loop_latency_probe.cpp)
target_link_libraries(helix_loop_latency_probe PRIVATE helix_dds helix_warnings)
# A fixed delay on a namespace's packets for the namespace tests (the kernel here has no netem),
# through netfilter's NFQUEUE with libnetfilter_queue (Debian libnetfilter-queue-dev); without
# it the tests skip the delay, saying why.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(NETFILTER_QUEUE IMPORTED_TARGET libnetfilter_queue)
endif()
set(HELIX_LINK_DELAY "")
if(NETFILTER_QUEUE_FOUND)
  add_executable(helix_link_delay link_delay.cpp)
  target_link_libraries(helix_link_delay PRIVATE PkgConfig::NETFILTER_QUEUE helix_warnings)
  set(HELIX_LINK_DELAY "$<TARGET_FILE:helix_link_delay>")
endif()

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

# Every executable a test starts, by path, in one header (executables.hpp.in).
set(HELIX_TEST_EXECUTABLES helix helix-library-server helix-smoother helix-sim helix-replay helix-px4-bridge
  helix-view
  helix-estimator helix-controller helix_dds_probe helix_path_client helix_sim_driver
  helix_estimator_probe helix_controller_probe helix_loop_latency_probe)
if(NETFILTER_QUEUE_FOUND)
  list(APPEND HELIX_TEST_EXECUTABLES helix_link_delay)
endif()
find_program(HELIX_NODE node)
if(NOT HELIX_NODE)
  set(HELIX_NODE "")
endif()
configure_file(executables.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/executables.hpp.genex @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/include/executables.hpp
  INPUT ${CMAKE_CURRENT_BINARY_DIR}/executables.hpp.genex)

# Every integration test executable and what they start (the sanitizer pass builds this target
# and helix_unit_tests, not the benchmarks).
add_custom_target(helix_integration_tests)

# helix_integration_test(TARGET SOURCE TIMEOUT seconds [SLOW] [SERIAL] [LIBRARIES ...]): a
# GoogleTest executable whose tests start the project's executables; SLOW ones need the subset
# library, SERIAL ones run with no other test beside them.
function(helix_integration_test target source)
  cmake_parse_arguments(ARG "SLOW;SERIAL" "TIMEOUT" "LIBRARIES" ${ARGN})
  set(serial "")
  if(ARG_SERIAL)
    set(serial RUN_SERIAL TRUE)
  endif()
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE helix_test_support ${ARG_LIBRARIES} GTest::gtest_main
    helix_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
  add_dependencies(${target} ${HELIX_TEST_EXECUTABLES})
  add_dependencies(helix_integration_tests ${target})
  # GCC 12 with -fsanitize=address warns "may be used uninitialized" inside libstdc++'s
  # std::regex, which tests use (one of that warning's documented false positives with the
  # sanitizers): a warning there, still an error in the plain build.
  if(HELIX_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
  endif()
  if(ARG_SLOW)
    # One label: gtest_discover_tests writes a list-valued property out unquoted (CMake 3.25),
    # so "integration;slow" became LABELS integration and -LE slow kept these tests.
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${ARG_TIMEOUT}
      FIXTURES_REQUIRED subset_library LABELS slow)
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${ARG_TIMEOUT}
      LABELS integration ${serial})
  endif()
endfunction()

# The DDS layer: topics, QoS, discovery, the CLI's subscribers.
helix_integration_test(helix_test_integration dds_layer_test.cpp TIMEOUT 120)
# The QoS profiles' resource limits against the contract (in-process, one participant).
helix_integration_test(helix_test_qos_limits qos_limits_test.cpp TIMEOUT 60 LIBRARIES helix_dds)
# helix-library-server: a late joiner gets the library, trim requests, refusals.
helix_integration_test(helix_test_library_server library_server_test.cpp TIMEOUT 300)
# helix-smoother fed by helix-library-server.
helix_integration_test(helix_test_smoother_service smoother_service_test.cpp TIMEOUT 300)
# helix-sim and helix-replay on the vehicle topics.
helix_integration_test(helix_test_sim_service sim_service_test.cpp TIMEOUT 120)
# The experiment's system file flown by helix launch on a short mission, plain and secure (domains
# 190-192); the compatibilized flight's recording replayed into helix-view in chromium (193).
helix_integration_test(helix_test_experiment experiment_test.cpp TIMEOUT 600 SLOW
  LIBRARIES helix_flight nlohmann_json::nlohmann_json)
# helix-estimator in the lock-step loop with helix-sim (domain 160).
helix_integration_test(helix_test_estimator_service estimator_service_test.cpp TIMEOUT 300)
# helix-controller flying a plan with the whole loop as separate processes (domain 170).
helix_integration_test(helix_test_controller_service controller_service_test.cpp TIMEOUT 180)
# helix launch (domains 180-183; 184 is the sim test of SIGTERM before its loop): library server
# and smoother brought up by health, helix plan --remote as the job; a service killed and a
# SIGINT to the launcher leave no process behind.
helix_integration_test(helix_test_launch_integration launch_test.cpp TIMEOUT 120)
# helix record: a lock-step run recorded and exported, SIGINT and SIGKILL (domains 175-177); the
# reference MCAP readers; helix-replay of a recording (domains 231-232).
helix_integration_test(helix_test_record_service record_test.cpp TIMEOUT 120
  LIBRARIES helix_recording)
# helix-view read as a page reads it: a lock-step run reaches every page, SIGTERM ends it, bad
# options refused (domains 225-226).
helix_integration_test(helix_test_view_service view_test.cpp TIMEOUT 120
  LIBRARIES PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json)
# DDS-Security: the files of deploy/security, a stranger and a forger refused by helix-sim, the
# wire captured on the loopback (domains 200-206).
helix_integration_test(helix_test_security security_test.cpp TIMEOUT 180 LIBRARIES helix_dds)
target_sources(helix_test_security PRIVATE sample_trajectory.cpp)
# Several hosts as network namespaces (root; skipped where they cannot be made): each of the
# three deployments of docs/deploy.md joining two namespaces (domains and subnets 151-153).
helix_integration_test(helix_test_hosts hosts_test.cpp TIMEOUT 120)
# The whole system as seven namespaces on the Discovery Server, a plan flown across them in real
# time and the controller's link cut (150). Real time, so it runs alone (SERIAL): a loaded
# machine delayed an estimate past the controller's 40 ms staleness limit (seen once in the suite
# beside clang-tidy: FAILSAFE). The sanitized pass leaves the namespace tests out
# (deploy/test.sh): their services are the ones the other tests run.
helix_integration_test(helix_test_hosts_flight hosts_flight_test.cpp TIMEOUT 300 SERIAL)

# helix-px4-bridge against a test playing PX4 v1.15's uXRCE-DDS side: PX4's topic names, type
# names and QoS, written in the test (domains 215-218).
helix_integration_test(helix_test_px4_bridge px4_bridge_test.cpp TIMEOUT 120
  LIBRARIES helix_dds helix_px4_idl)
