# helix_smoother: the path smoother of section III (issue 5): closed-form compatibilization of a
# way-point path with the motion library (primitives 1-3), the section IV-C baselines, sampling of
# the goal trajectory, a kinematic motion library for tests and demos, and the mission file.
if(NOT TARGET helix_library)
  message(STATUS "helix_smoother: skipped (needs helix_library)")
  return()
endif()
add_library(helix_smoother STATIC
  kinematic_library.cpp
  library_index.cpp
  turn_primitive.cpp
  climb_primitive.cpp
  spiral_primitive.cpp
  plan.cpp
  mission_check.cpp
  smoother.cpp
  sampler.cpp
  baselines.cpp
  fillet.cpp
  mission_file.cpp
  sized_plan.cpp)
target_include_directories(helix_smoother PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_smoother PUBLIC helix_library helix_kinematics Eigen3::Eigen yaml-cpp
                                     PRIVATE helix_config helix_warnings)
