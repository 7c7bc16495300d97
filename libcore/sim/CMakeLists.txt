# helix_sim: the vehicle simulator (issue 6): the flight-dynamics model integrated with SUNDIALS
# CVODE (or RK4) at the control rate, actuators, sensors, turbulence, wind; pure computation.
add_library(helix_sim STATIC
  actuators.cpp
  command_status.cpp
  cvode_integrator.cpp
  dynamics.cpp
  integrator.cpp
  rk4_integrator.cpp
  sensors.cpp
  sim_config.cpp
  simulator.cpp
  turbulence.cpp)
target_include_directories(helix_sim PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_sim
  PUBLIC helix_vehicle helix_kinematics SUNDIALS::cvode SUNDIALS::nvecserial
         SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense yaml-cpp
  PRIVATE helix_config helix_warnings)
