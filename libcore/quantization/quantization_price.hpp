// The price of quantization (issue 16): the method flies a transition as a chain of stored
// primitives (section III); the continuous minimum-time optimal-control problem of the same
// geometric task, with the same model and constraints (26f), flies it as fast as the vehicle can.
// Both are timed from the start of the compatibilized transition to a common point of the
// outgoing line, the one reached later continuing at the trim speed.
#pragma once

#include <cmath>
#include <string>

#include "library/motion_library.hpp"
#include "primitives/maneuver_solver.hpp"
#include "vehicle/model.hpp"

namespace helix::quantization {

enum class Task {
  kTurn,   // a 90 degree turn between two level legs (primitive 1)
  kClimb,  // an altitude change between two level legs on one line (primitive 2)
};

struct PriceRequest {
  Task task = Task::kTurn;
  double speed = 30.0;         // m/s, the straight-and-level trim of both legs
  double turn_angle = M_PI_2;  // rad, kTurn: +pi/2 (right) or -pi/2 (left)
  double climb = 30.0;         // m, kClimb: positive up
  double leg = 1000.0;         // m, horizontal length of each leg of the two-segment mission
  // The continuous problem's cost: Delta t plus this weight on the control rates (26a), a
  // regularisation only (no control-deviation term).
  double rate_weight = 0.01;
};

struct PriceResult {
  bool ok = false;
  std::string reason;  // why not; empty when ok
  // The compatibilized transition: from the start of its first maneuver to the end of its last.
  double plan_duration = 0.0;  // s
  double plan_along = 0.0;     // m, where it joins the outgoing line, along it (see below)
  // The continuous problem from the same start state and point, ending on the outgoing line.
  double continuous_duration = 0.0;  // s
  double continuous_along = 0.0;     // m
  double continuous_max_load_factor = 0.0;
  int continuous_elements = 0;
  double continuous_violation = 0.0;   // scaled, of its final grid
  double continuous_optimality = 0.0;  // KKT residual of its final grid
  // Both timed to the common point max(plan_along, continuous_along), at the trim speed after
  // their own end: plan_time = plan_duration + (common - plan_along) / V, likewise continuous.
  double plan_time = 0.0;        // s
  double continuous_time = 0.0;  // s
  double excess = 0.0;           // plan_time / continuous_time - 1
};

// "along" is measured from the transition's start point, along the outgoing line's direction:
// for kTurn the outgoing heading (east for a right turn from north), for kClimb north.
// `base` carries the solver settings (grids, verification); n_max is the plan's maneuvers'.
// Needs the library's straight-and-level trim at `speed` and what the smoother uses for the task;
// not ok (with the reason) when the plan or the continuous problem fails. |turn_angle| must be
// pi/2 (the end-on-the-line condition is one component of Delta r).
PriceResult price_of_quantization(const vehicle::VehicleParams& params,
                                  const library::MotionLibrary& library,
                                  const PriceRequest& request,
                                  const primitives::ManeuverOptions& base = {});

// The common-point timing above, on its own.
struct CommonPointTimes {
  double plan = 0.0;
  double continuous = 0.0;
};
CommonPointTimes common_point_times(double plan_duration, double plan_along,
                                    double continuous_duration, double continuous_along,
                                    double speed);

}  // namespace helix::quantization
