# helix_px4: PX4's conventions as helix's, for the PX4 bridge (issue 15): the vehicle_odometry of
# PX4's EKF2 as helix's vehicle estimate, a plan's goal sample as PX4's trajectory_setpoint, and
# PX4's microsecond timestamps. Plain structs of the px4_msgs fields (PX4 v1.15); the bridge
# service converts the DDS types to them.
add_library(helix_px4 STATIC odometry.cpp offboard_bridge.cpp setpoint.cpp)
target_include_directories(helix_px4 PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_px4 PUBLIC helix_control helix_smoother helix_kinematics Eigen3::Eigen
                                PRIVATE helix_warnings)
