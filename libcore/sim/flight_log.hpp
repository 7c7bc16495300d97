// The flight log helix-sim --record writes and helix-replay plays: CSV, one row per step, the
// header kFlightLogHeader (docs/vehicle-contract.md); SI, radians, NED.
#pragma once

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinematics/euler.hpp"
#include "sim/truth.hpp"

namespace helix::sim {

inline constexpr const char* kFlightLogHeader =
    "t,r_n,r_e,r_d,v_n,v_e,v_d,phi,theta,psi,p,q,r,a1,b1,theta0_mr,theta0_tr";

struct FlightLogRow {
  double t = 0.0;  // s
  Vec3 r_ned = Vec3::Zero();
  Vec3 v_ned = Vec3::Zero();
  kinematics::Euler321<double> attitude;  // rad
  Vec3 omega_body = Vec3::Zero();
  vehicle::Controls<double> controls;  // at the rotors (after the actuators)
};

struct FlightLogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

FlightLogRow to_log_row(const Truth& truth);

// A truth rebuilt from logged rows: the state and the controls as logged; v_body = alpha^T v_ned;
// the specific force from the velocity difference to `previous` (none: gravity only); no wind.
Truth to_truth(const FlightLogRow& row, const FlightLogRow* previous, std::uint64_t step,
               double gravity);

// Writes the header, then one row per write(); every row ends with a newline, so a log cut by
// kill -9 has at most one partial line, its last. An existing file is kept (FlightLogError
// "already exists") unless `overwrite`.
class FlightLogWriter {
 public:
  explicit FlightLogWriter(const std::string& path, bool overwrite = false);  // FlightLogError
  void write(const FlightLogRow& row);                                        // FlightLogError

 private:
  std::string path_;
  std::ofstream out_;
};

// The largest log read (checked before reading): about 4 h at 50 Hz, 110 MB of rows in memory.
inline constexpr std::uintmax_t kMaxFlightLogBytes = 256u << 20;

struct FlightLog {
  std::vector<FlightLogRow> rows;  // every complete row
  std::string dropped;             // what was left out (a partial last line), or empty
};

// Reads a whole log; errors name the file and line (header, field count, non-numbers, non-finite
// values, time not increasing), or the file (not a regular file, larger than
// kMaxFlightLogBytes). A last line without its newline is the row a writer killed mid-write left:
// it is dropped and said so in `dropped`, never parsed (a cut number can still parse).
FlightLog read_flight_log(const std::string& path);

}  // namespace helix::sim
