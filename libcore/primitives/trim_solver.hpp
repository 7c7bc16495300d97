// Trim trajectories (section II-B) solved with Ceres: the square problem (24) with 13 unknowns
// (v_body, omega_body, Euler 3-2-1 angles, u) and the optimisation form (25) (minimum power with
// inequality limits, augmented Lagrangian). Every result passes the envelope check or is
// refused with its reason.
#pragma once

#include <string>
#include <vector>

#include "library/motion_library.hpp"
#include "primitives/augmented_lagrangian.hpp"
#include "primitives/feasibility.hpp"
#include "vehicle/flight_condition.hpp"
#include "vehicle/model.hpp"

namespace helix::primitives {

// The 13th equation (24e).
enum class PilotingCondition {
  kSideslip,  // v_body . b2 = V sin(condition.sideslip) (null side-slip by default)
  kHeading,   // psi = heading (used automatically in hover, where (24e) degenerates)
  kRoll,      // phi = roll
};

struct TrimRequest {
  std::string name;
  vehicle::FlightCondition condition;  // speed |v|, climb rate (up +), turn rate, altitude
  PilotingCondition piloting = PilotingCondition::kSideslip;
  double heading = 0.0;  // rad, for kHeading and hover
  double roll = 0.0;     // rad, for kRoll
};

struct TrimSolverOptions {
  vehicle::Environment environment;
  EnvelopeLimits limits;
  double tolerance = 1e-9;  // max |residual| of (24) [m/s^2, rad/s^2, m/s, rad/s, rad]
  int max_iterations = 100;
  AlOptions al;  // optimisation form (25) only
};

enum class TrimStatus {
  kFeasible,        // converged and inside the envelope: a valid library trim
  kNotConverged,    // (24) or (25) not solved to the tolerance
  kInfeasible,      // solved, but outside the envelope (reason lists the limits)
  kInvalidRequest,  // e.g. |climb rate| > speed
};

struct TrimSolution {
  TrimStatus status = TrimStatus::kNotConverged;
  std::string reason;                // empty when feasible
  library::Trim trim;                // the solved trim (valid only when ok())
  vehicle::Outputs<double> outputs;  // model outputs at the solution
  bool ok() const { return status == TrimStatus::kFeasible; }
  // The vehicle state at the trim's altitude (air-relative: no wind).
  vehicle::State<double> state() const { return trim.state(trim.condition.altitude); }
};

const char* to_string(TrimStatus s);

// Square trim (24a-e), Levenberg-Marquardt with dense QR and autodiff Jacobians of the model.
// Starts from `warm_start` if given, else from a hover estimate with continuation in speed.
TrimSolution solve_trim(const vehicle::VehicleParams& params, const TrimRequest& request,
                        const TrimSolverOptions& options = {},
                        const library::Trim* warm_start = nullptr);

// Trims at speeds from..to (inclusive, step > 0), each warm-started from the previous one that
// converged (continuation along the sweep); a failed warm start is retried cold. Empty when
// step <= 0.
std::vector<TrimSolution> solve_trim_sweep(const vehicle::VehicleParams& params,
                                           const TrimRequest& base, double from, double to,
                                           double step, const TrimSolverOptions& options = {});

// Optimisation form (25): minimum power required subject to (24a-d) (the piloting condition is
// dropped, so the side-slip is free) and g <= 0: load factor, power available, flapping; the
// controls are bounded within their margins. Starts from the square trim (24).
TrimSolution solve_min_power_trim(const vehicle::VehicleParams& params, const TrimRequest& request,
                                  const TrimSolverOptions& options = {});

}  // namespace helix::primitives
