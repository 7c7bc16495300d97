# helix_crosscheck: IPOPT on the maneuver transcription's NLP, the cross-check of the augmented
# Lagrangian's optimality and speed (issue 16). Built with HELIX_WITH_IPOPT only.
add_library(helix_crosscheck STATIC ipopt_grid_solver.cpp)
target_include_directories(helix_crosscheck PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_crosscheck PUBLIC helix_primitives PRIVATE PkgConfig::IPOPT helix_warnings)
target_compile_definitions(helix_crosscheck PUBLIC HELIX_WITH_IPOPT=1)
