// The flight CSV both `helix controller fly --trace` and `helix record export` (flight.csv) write,
// so one report reads either: per control step t, truth r, goal r*, outputs y and goal y*
// (section IV-B), load factor and its goal, commanded controls, control mode (SI, rad).
#pragma once

#include <ostream>
#include <string_view>

#include "control/tracking_outputs.hpp"
#include "kinematics/types.hpp"
#include "vehicle/model.hpp"

namespace helix::record {

struct FlightRow {
  double t = 0.0;                                                      // s, sim time
  kinematics::Vec3<double> r_ned = kinematics::Vec3<double>::Zero();   // m, truth
  kinematics::Vec3<double> r_goal = kinematics::Vec3<double>::Zero();  // m, r*
  control::OutputVector y = control::OutputVector::Zero();             // y (truth)
  control::OutputVector y_goal = control::OutputVector::Zero();        // y*
  double load_factor = 1.0, load_factor_goal = 1.0;
  vehicle::Controls<double> controls;  // rad, commanded
  std::string_view mode;               // "idle", "manual", "trim_hold", "tracking", "failsafe"
};

// "t,n,e,d,n_goal,e_goal,d_goal,speed,...,theta,speed_goal,...,theta_goal,load_factor,
// load_factor_goal,a1,b1,theta0_mr,theta0_tr,mode", without the line end (a writer may add
// columns after these).
void write_flight_header(std::ostream& out);
// One row in those columns at the stream's precision, without the line end.
void write_flight_row(std::ostream& out, const FlightRow& row);

}  // namespace helix::record
