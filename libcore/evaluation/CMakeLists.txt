# helix_evaluation: the estimator's Monte-Carlo evaluation against the simulator's truth (issue
# 11): the simulator and the estimator in-process, a scripted manoeuvring flight flown by a test
# pilot (full-state LQR on the truth, not the paper's controller), chi^2 consistency statistics.
add_library(helix_evaluation STATIC
  chi_square.cpp
  monte_carlo.cpp
  scenario.cpp
  sim_feed.cpp
  test_pilot.cpp)
target_include_directories(helix_evaluation PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_evaluation PUBLIC helix_estimator helix_sim helix_primitives helix_vehicle
                                       PRIVATE helix_warnings)
