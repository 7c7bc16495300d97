# helix-sim (the simulated vehicle on the contract's topics) and helix-replay (a recording played
# back onto its topics: the replay bridge).
add_executable(helix-sim main.cpp)
target_link_libraries(helix-sim PRIVATE helix_vehicle_convert helix_sim helix_primitives helix_dds
  helix_vehicle helix_warnings)
target_compile_definitions(helix-sim PRIVATE
  HELIX_VEHICLE_DATA_DIR="${HELIX_VEHICLE_DATA_DIR}"
  HELIX_SIM_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/deploy/sim/default.yaml")

add_executable(helix-replay replay_main.cpp)
target_link_libraries(helix-replay PRIVATE helix_dds helix_recorder helix_warnings)

install(TARGETS helix-sim helix-replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
