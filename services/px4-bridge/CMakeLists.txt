# helix-px4-bridge (issue 15): a PX4 v1.15 vehicle on helix's contract through uXRCE-DDS.
add_library(helix_px4_convert STATIC px4_convert.cpp)
target_include_directories(helix_px4_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_px4_convert PUBLIC helix_px4 helix_px4_idl helix_idl
  PRIVATE helix_convert helix_warnings)
add_executable(helix-px4-bridge main.cpp)
target_link_libraries(helix-px4-bridge PRIVATE helix_px4_convert helix_control_convert
  helix_plan_convert helix_dds helix_warnings)
install(TARGETS helix-px4-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
