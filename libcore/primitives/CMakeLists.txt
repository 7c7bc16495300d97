# helix_primitives: the offline solvers of the motion primitives (issue 4): Ceres trims (24)-(25),
# maneuver optimal control (26) by direct transcription (31)-(33) with an augmented-Lagrangian
# loop, and the CVODE re-simulation check.
add_library(helix_primitives STATIC
  augmented_lagrangian.cpp
  feasibility.cpp
  kkt_residual.cpp
  maneuver_solver.cpp
  model_cache.cpp
  refinement.cpp
  dynamics_jacobian.cpp
  transcription.cpp
  trim_solver.cpp
  verification.cpp)
target_include_directories(helix_primitives PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_primitives
  PUBLIC helix_library helix_vehicle Ceres::ceres SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense
         SUNDIALS::sunmatrixdense
  PRIVATE helix_warnings)
