# helix_estimator: the state estimator of section IV-B (issue 11): an error-state EKF driven by
# the IMU, fusing GNSS, heading and air data at their own instants; pure computation.
add_library(helix_estimator STATIC
  alignment.cpp
  estimator.cpp
  estimator_config.cpp)
target_include_directories(helix_estimator PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_estimator PUBLIC helix_kinematics helix_config Eigen3::Eigen
                                      PRIVATE helix_warnings)
