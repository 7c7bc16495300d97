# helix-smoother: path requests answered with planned trajectories.
add_executable(helix-smoother main.cpp)
target_link_libraries(helix-smoother PRIVATE helix_plan_convert helix_dds helix_warnings)
install(TARGETS helix-smoother RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
