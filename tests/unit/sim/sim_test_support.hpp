// Shared helpers of the sim unit tests: the Lynx data file and its trims.
#pragma once

#include <string>

#include "trim_point.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::sim::test {

// The simulator's step in these tests: 50 Hz, the control period of the paper's experiment.
constexpr double kStep = 0.02;

inline const vehicle::VehicleParams& lynx() {
  static const vehicle::VehicleParams p =
      vehicle::load_vehicle_file(std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml");
  return p;
}

// Lynx trims at 100 m: 20 m/s level, and a 20 m/s level right turn at 0.1 rad/s.
inline const helix::test::TrimPoint& level_trim() {
  static const helix::test::TrimPoint t =
      helix::test::trim_point(lynx(), vehicle::FlightCondition{20.0, 0.0, 0.0, 100.0, 0.0});
  return t;
}

inline const helix::test::TrimPoint& turn_trim() {
  static const helix::test::TrimPoint t =
      helix::test::trim_point(lynx(), vehicle::FlightCondition{20.0, 0.0, 0.1, 100.0, 0.0});
  return t;
}

}  // namespace helix::sim::test
