# helix_control: the tracking layer of section IV-B: closest point (64-65), the optimal
# output-feedback LQR per trim (66, Moerder-Calise) and the drift/heading compensator (67-68).
add_library(helix_control STATIC lyapunov.cpp lqr.cpp output_feedback.cpp gain_design.cpp
  gain_schedule.cpp closest_point.cpp tracking_controller.cpp)
target_include_directories(helix_control PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_control PUBLIC helix_smoother helix_library helix_vehicle Eigen3::Eigen helix_config
                                    PRIVATE helix_warnings)
