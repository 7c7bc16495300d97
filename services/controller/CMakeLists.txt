# helix-controller: the tracking controller (issue 12) on the control contract's topics.
add_executable(helix-controller main.cpp)
target_link_libraries(helix-controller PRIVATE helix_control_convert helix_plan_convert helix_vehicle
  helix_dds helix_warnings)
target_compile_definitions(helix-controller PRIVATE
  HELIX_CONTROLLER_DEFAULT_VEHICLE="${PROJECT_SOURCE_DIR}/libcore/vehicle/data/lynx.yaml")
install(TARGETS helix-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
