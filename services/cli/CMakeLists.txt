# helix: the user-facing CLI. One file per subcommand group (commands.hpp).
add_executable(helix
  main.cpp
  topics_command.cpp
  kinematics_command.cpp
  dds_command.cpp
  model_command.cpp
  library_command.cpp
  library_remote_command.cpp
  crosscheck_command.cpp
  quantization_command.cpp
  plan_command.cpp
  plan_remote_command.cpp
  controller_command.cpp
  estimator_command.cpp
  flight_json.cpp
  report_command.cpp
  control_command.cpp
  launch_command.cpp
  record_command.cpp)
target_include_directories(helix PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix PRIVATE helix_dds helix_kinematics helix_vehicle helix_library
  helix_library_runner helix_convert helix_smoother helix_primitives helix_flight helix_evaluation
  helix_launcher helix_plan_convert helix_recorder helix_quantization
  CLI11::CLI11 nlohmann_json::nlohmann_json helix_warnings)
target_compile_definitions(helix PRIVATE HELIX_VEHICLE_DATA_DIR="${HELIX_VEHICLE_DATA_DIR}"
  HELIX_SIM_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/deploy/sim/default.yaml")
if(HELIX_WITH_IPOPT)
  target_link_libraries(helix PRIVATE helix_crosscheck)
endif()
install(TARGETS helix RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
