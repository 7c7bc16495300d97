# helix-smoother: path requests answered with planned trajectories, accepted ones stored.
add_executable(helix-smoother main.cpp plan_store.cpp)
target_link_libraries(helix-smoother PRIVATE helix_plan_convert helix_dds helix_config
  helix_warnings)
install(TARGETS helix-smoother RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
