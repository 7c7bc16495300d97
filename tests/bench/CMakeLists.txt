# Google Benchmark targets, one per libcore module (helix_bench_<module>), and the
# lock-step simulator over DDS. Run: build/tests/bench/helix_bench_<module>.
set(HELIX_VEHICLE_DATA "${PROJECT_SOURCE_DIR}/libcore/vehicle/data")

add_executable(helix_bench_kinematics kinematics_bench.cpp)
target_link_libraries(helix_bench_kinematics PRIVATE helix_kinematics benchmark::benchmark_main helix_warnings)

add_executable(helix_bench_vehicle vehicle_bench.cpp)
target_link_libraries(helix_bench_vehicle PRIVATE helix_vehicle helix_test_trim Ceres::ceres benchmark::benchmark_main helix_warnings)

add_executable(helix_bench_library library_bench.cpp)
target_link_libraries(helix_bench_library PRIVATE helix_library benchmark::benchmark_main helix_warnings)

add_executable(helix_bench_primitives primitives_bench.cpp)
target_link_libraries(helix_bench_primitives PRIVATE helix_primitives benchmark::benchmark_main helix_warnings)
target_compile_definitions(helix_bench_primitives PRIVATE HELIX_VEHICLE_DATA_DIR="${HELIX_VEHICLE_DATA}")
if(HELIX_WITH_IPOPT)
  target_link_libraries(helix_bench_primitives PRIVATE helix_crosscheck)
endif()

add_executable(helix_bench_smoother smoother_bench.cpp)
target_link_libraries(helix_bench_smoother PRIVATE helix_smoother helix_allocation_counter
  benchmark::benchmark_main helix_warnings)

add_executable(helix_bench_sim sim_bench.cpp)
target_link_libraries(helix_bench_sim PRIVATE helix_sim helix_test_trim benchmark::benchmark_main helix_warnings)
target_compile_definitions(helix_bench_sim PRIVATE HELIX_VEHICLE_DATA_DIR="${HELIX_VEHICLE_DATA}")

add_executable(helix_bench_sim_service sim_service_bench.cpp)
target_link_libraries(helix_bench_sim_service PRIVATE helix_test_support helix_warnings)
target_compile_definitions(helix_bench_sim_service PRIVATE
  HELIX_SIM_PATH="$<TARGET_FILE:helix-sim>"
  HELIX_SIM_DRIVER_PATH="$<TARGET_FILE:helix_sim_driver>")
add_dependencies(helix_bench_sim_service helix-sim helix_sim_driver)

add_executable(helix_bench_estimator estimator_bench.cpp)
target_include_directories(helix_bench_estimator PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(helix_bench_estimator PRIVATE helix_evaluation benchmark::benchmark_main
  helix_warnings)
target_compile_definitions(helix_bench_estimator PRIVATE HELIX_VEHICLE_DATA_DIR="${HELIX_VEHICLE_DATA}")

add_executable(helix_bench_estimator_service estimator_service_bench.cpp)
target_include_directories(helix_bench_estimator_service PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(helix_bench_estimator_service PRIVATE helix_test_support helix_evaluation
  helix_vehicle_convert helix_dds helix_warnings)
target_compile_definitions(helix_bench_estimator_service PRIVATE
  HELIX_VEHICLE_DATA_DIR="${HELIX_VEHICLE_DATA}"
  HELIX_ESTIMATOR_PATH="$<TARGET_FILE:helix-estimator>")
add_dependencies(helix_bench_estimator_service helix-estimator)

add_executable(helix_bench_control control_bench.cpp)
target_include_directories(helix_bench_control PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/tests/unit/control)
target_link_libraries(helix_bench_control PRIVATE helix_control helix_primitives helix_sim
  helix_allocation_counter benchmark::benchmark_main helix_warnings)
target_compile_definitions(helix_bench_control PRIVATE HELIX_VEHICLE_DATA_DIR="${HELIX_VEHICLE_DATA}")

add_executable(helix_bench_controller_service controller_service_bench.cpp)
target_include_directories(helix_bench_controller_service PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/unit/control)
target_link_libraries(helix_bench_controller_service PRIVATE helix_test_support
  helix_control_convert helix_primitives helix_sim helix_dds helix_warnings)
target_compile_definitions(helix_bench_controller_service PRIVATE
  HELIX_VEHICLE_DATA_DIR="${HELIX_VEHICLE_DATA}"
  HELIX_CONTROLLER_PATH="$<TARGET_FILE:helix-controller>")
add_dependencies(helix_bench_controller_service helix-controller)

add_executable(helix_bench_recording recording_bench.cpp)
target_link_libraries(helix_bench_recording PRIVATE helix_recording benchmark::benchmark_main
  helix_warnings)

add_executable(helix_bench_view view_bench.cpp)
target_link_libraries(helix_bench_view PRIVATE helix_view_model benchmark::benchmark_main
  helix_warnings)
