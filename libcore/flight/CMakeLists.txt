# helix_flight: the closed loop of section IV-B flown in-process (sim + controller + plan), its
# trace and the figures of section IV-C.
add_library(helix_flight STATIC closed_loop.cpp flight_metrics.cpp flight_csv.cpp
  paper_criteria.cpp nelder_mead.cpp gain_tuning.cpp)
target_include_directories(helix_flight PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_flight PUBLIC helix_control helix_sim helix_evaluation PRIVATE helix_warnings)
