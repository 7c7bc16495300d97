# helix-estimator: the state estimator (issue 11) on the vehicle contract's topics.
add_executable(helix-estimator main.cpp)
target_link_libraries(helix-estimator PRIVATE helix_estimate_convert helix_estimator helix_dds
  helix_warnings)
target_compile_definitions(helix-estimator PRIVATE
  HELIX_ESTIMATOR_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/deploy/estimator/default.yaml")
install(TARGETS helix-estimator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
