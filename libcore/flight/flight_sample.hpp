// One control period of a flight as the figures of section IV-C need it: the truth, the goal of
// the closest point (64), the command. The in-process loop (closed_loop.hpp) and the recording of
// a distributed run (helix record export) both produce them; the figures are computed from them
// alone (flight_metrics.hpp), so a run's report can be recomputed from its files.
#pragma once

#include "control/tracking_controller.hpp"
#include "control/tracking_outputs.hpp"
#include "smoother/plan.hpp"
#include "vehicle/model.hpp"

namespace helix::flight {

struct FlightSample {
  double t = 0.0;                                                // s, sim time
  smoother::Vec3d r_ned = smoother::Vec3d::Zero();               // m, truth
  smoother::Vec3d r_goal = smoother::Vec3d::Zero();              // m, closest point r* (64)
  control::OutputVector y = control::OutputVector::Zero();       // truth outputs
  control::OutputVector y_goal = control::OutputVector::Zero();  // y* (64)
  double load_factor = 1.0;                                      // truth n
  double load_factor_goal = 1.0;                                 // planned n at the closest point
  vehicle::Controls<double> controls;                            // rad, commanded u
  vehicle::Controls<double> controls_goal;                       // rad, u*
  control::ControlMode mode = control::ControlMode::kIdle;
  bool scored = false;               // tracking the plan itself (TRACKING, past any lead-in)
  bool trajectory_complete = false;  // the closest point reached the plan's end
  double estimate_error = 0.0;       // m, |r_estimate - r_ned| (0 on truth feedback)
};

// The truth outputs y of section IV-B for a state flown with inertial velocity v_ned.
control::OutputVector truth_outputs(const smoother::Vec3d& v_ned, const smoother::Vec3d& omega_body,
                                    const kinematics::Euler321<double>& attitude);

}  // namespace helix::flight
