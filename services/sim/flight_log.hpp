// The flight log helix-sim --record writes and helix-replay plays: CSV, one row per step, the
// header kFlightLogHeader (docs/sim-service.md); SI, radians, NED.
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinematics/euler.hpp"
#include "sim/truth.hpp"

namespace helix::sim_service {

inline constexpr const char* kFlightLogHeader =
    "t,r_n,r_e,r_d,v_n,v_e,v_d,phi,theta,psi,p,q,r,a1,b1,theta0_mr,theta0_tr";

struct FlightLogRow {
  double t = 0.0;  // s
  sim::Vec3 r_ned = sim::Vec3::Zero();
  sim::Vec3 v_ned = sim::Vec3::Zero();
  kinematics::Euler321<double> attitude;  // rad
  sim::Vec3 omega_body = sim::Vec3::Zero();
  vehicle::Controls<double> controls;  // at the rotors (after the actuators)
};

struct FlightLogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

FlightLogRow to_log_row(const sim::Truth& truth);

// A truth rebuilt from logged rows: the state and the controls as logged; v_body = alpha^T v_ned;
// the specific force from the velocity difference to `previous` (none: gravity only); no wind.
sim::Truth to_truth(const FlightLogRow& row, const FlightLogRow* previous, std::uint64_t step,
                    double gravity);

class FlightLogWriter {
 public:
  explicit FlightLogWriter(const std::string& path);  // throws FlightLogError
  void write(const FlightLogRow& row);                // throws FlightLogError

 private:
  std::string path_;
  std::ofstream out_;
};

// Reads a whole log; errors name the file and line (header, field count, non-numbers, non-finite
// values, time not increasing).
std::vector<FlightLogRow> read_flight_log(const std::string& path);

}  // namespace helix::sim_service
