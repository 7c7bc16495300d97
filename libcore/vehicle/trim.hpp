// Trim (24) in the two-angle attitude form flying North: speed V = |v|, climb rate Vz, turn rate
// about e3 and the piloting condition v_body . b2 = V sin(sideslip), solved by damped Newton with
// exact Jacobians from ceres::Jet. Residuals are the body accelerations (24a, 24b).
#pragma once

#include <string>
#include <vector>

#include "vehicle/model.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::vehicle {

struct FlightCondition {
  double speed = 0.0;       // m/s, |v| (airspeed, no wind)
  double climb_rate = 0.0;  // m/s, positive up
  double turn_rate = 0.0;   // rad/s about e3 (down): positive turns right
  double altitude = 0.0;    // m
  double sideslip = 0.0;    // rad, piloting condition v_body . b2 = V sin(sideslip)
};

struct TrimOptions {
  int max_iterations = 60;
  double tolerance = 1e-9;  // max |residual| [m/s^2, rad/s^2]
};

struct TrimResult {
  FlightCondition condition;
  State<double> state;
  Controls<double> controls;
  Outputs<double> outputs;
  double residual_norm = 0.0;  // max |residual|
  int iterations = 0;
  enum class Status { kConverged, kNotConverged, kInvalidCondition };
  Status status = Status::kNotConverged;
  std::string reason;                    // empty when converged, else why not
  std::vector<std::string> limit_notes;  // feasibility: controls and power beyond limits (24 note)
  bool ok() const { return status == Status::kConverged; }
};

// Solves the trim; `warm_start` (a neighbouring trim) gives the starting point, otherwise a hover
// estimate with continuation in speed when the direct solve fails. Never throws for physics;
// check `ok()`.
TrimResult trim(const VehicleParams& params, const FlightCondition& condition,
                const Environment& env = {}, const TrimResult* warm_start = nullptr,
                const TrimOptions& options = {});

// Trims at speeds from..to (inclusive, step > 0) with warm starts (continuation).
std::vector<TrimResult> trim_sweep(const VehicleParams& params, const FlightCondition& base,
                                   double from, double to, double step,
                                   const Environment& env = {});

}  // namespace helix::vehicle
