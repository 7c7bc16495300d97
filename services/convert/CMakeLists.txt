# IDL <-> libcore conversions, one file per pair of type families (architecture.md); the only
# code that knows both the topic contract and libcore. Unit tests: tests/unit/convert.
# helix_convert: the building blocks (common.idl) and the motion library (library.idl).
add_library(helix_convert STATIC common_convert.cpp library_convert.cpp)
target_include_directories(helix_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_convert PUBLIC helix_idl helix_library PRIVATE helix_warnings)

# helix_plan_convert: path requests and planned trajectories (planning.idl) <-> libcore/smoother.
add_library(helix_plan_convert STATIC mission_convert.cpp plan_convert.cpp)
target_link_libraries(helix_plan_convert PUBLIC helix_convert helix_smoother PRIVATE helix_warnings)

# helix_vehicle_convert: truth, sensor samples (vehicle.idl), the sim clock and health (sim.idl,
# health.idl) <-> libcore/sim.
add_library(helix_vehicle_convert STATIC vehicle_convert.cpp sim_convert.cpp)
target_link_libraries(helix_vehicle_convert PUBLIC helix_convert helix_sim PRIVATE helix_warnings)

# helix_estimate_convert: sensor samples and the state estimate (vehicle.idl) <-> libcore/estimator.
add_library(helix_estimate_convert STATIC estimate_convert.cpp)
target_link_libraries(helix_estimate_convert PUBLIC helix_vehicle_convert helix_estimator
  PRIVATE helix_warnings)

# helix_control_convert: the state fed back, mode requests, actuator commands and tracking status
# (control.idl) <-> libcore/control.
add_library(helix_control_convert STATIC control_convert.cpp)
target_link_libraries(helix_control_convert PUBLIC helix_convert helix_control PRIVATE helix_warnings)
# helix_health_convert: a heartbeat's state (health.idl) -> libcore/launch, for `helix launch`.
add_library(helix_health_convert STATIC health_convert.cpp)
target_include_directories(helix_health_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_health_convert PUBLIC helix_idl helix_launch PRIVATE helix_warnings)
