#include "control_convert.hpp"

#include <stdexcept>

#include "common_convert.hpp"

namespace helix::convert {

helix::ControlMode to_idl(control::ControlMode mode) {
  switch (mode) {
    case control::ControlMode::kIdle:
      return helix::CONTROL_MODE_IDLE;
    case control::ControlMode::kManual:
      return helix::CONTROL_MODE_MANUAL;
    case control::ControlMode::kTrimHold:
      return helix::CONTROL_MODE_TRIM_HOLD;
    case control::ControlMode::kTracking:
      return helix::CONTROL_MODE_TRACKING;
    case control::ControlMode::kFailsafe:
      return helix::CONTROL_MODE_FAILSAFE;
  }
  return helix::CONTROL_MODE_FAILSAFE;
}

control::ControlMode from_idl(helix::ControlMode mode) {
  switch (mode) {
    case helix::CONTROL_MODE_IDLE:
      return control::ControlMode::kIdle;
    case helix::CONTROL_MODE_MANUAL:
      return control::ControlMode::kManual;
    case helix::CONTROL_MODE_TRIM_HOLD:
      return control::ControlMode::kTrimHold;
    case helix::CONTROL_MODE_TRACKING:
      return control::ControlMode::kTracking;
    case helix::CONTROL_MODE_FAILSAFE:
      return control::ControlMode::kFailsafe;
  }
  throw std::invalid_argument("control_mode: unknown value " +
                              std::to_string(static_cast<int>(mode)));
}

control::VehicleEstimate to_control(const helix::StateEstimate& e) {
  control::VehicleEstimate out;
  out.t = from_idl_time(e.stamp());
  out.r_ned = from_idl(e.r_ned());
  out.v_ned = from_idl(e.v_ned());
  out.omega_body = from_idl(e.omega_body());
  out.attitude = from_idl(e.attitude());
  out.load_factor = e.load_factor();
  out.valid =
      e.status() == helix::ESTIMATOR_STATUS_VALID || e.status() == helix::ESTIMATOR_STATUS_DEGRADED;
  return out;
}

control::VehicleEstimate to_control(const helix::VehicleState& s) {
  control::VehicleEstimate out;
  out.t = from_idl_time(s.stamp());
  out.r_ned = from_idl(s.r_ned());
  out.v_ned = from_idl(s.v_ned());
  out.omega_body = from_idl(s.omega_body());
  out.attitude = from_idl(s.attitude());
  out.load_factor = s.load_factor();
  out.valid = true;
  return out;
}

control::ModeRequest from_idl(const helix::ControlModeRequest& r) {
  if (r.schema_version() != helix::SCHEMA_VERSION) {
    throw std::invalid_argument("control mode request: schema_version " +
                                std::to_string(r.schema_version()) + ", expected " +
                                std::to_string(helix::SCHEMA_VERSION));
  }
  if (r.request_id() == helix::NO_ID) {
    throw std::invalid_argument("control mode request: request_id is NO_ID (ids start at 1)");
  }
  control::ModeRequest out;
  out.mode = from_idl(r.control_mode());
  out.trim_id = r.trim_id();
  out.manual = from_idl(r.manual_controls());
  return out;
}

helix::TrackingOutputs to_idl_outputs(const control::OutputVector& y) {
  helix::TrackingOutputs out;
  out.speed(y(0));
  out.v_body_y(y(1));
  out.climb_rate(y(2));
  out.p(y(3));
  out.q(y(4));
  out.turn_rate(y(5));
  out.phi(y(6));
  out.theta(y(7));
  return out;
}

control::OutputVector from_idl(const helix::TrackingOutputs& y) {
  control::OutputVector out;
  out << y.speed(), y.v_body_y(), y.climb_rate(), y.p(), y.q(), y.turn_rate(), y.phi(), y.theta();
  return out;
}

void to_idl(const control::ControlOutput& o, const ControlContext& c, std::uint64_t sequence,
            helix::ActuatorCommand& out) {
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(c.vehicle_id);
  out.stamp(to_idl_time(c.stamp));
  out.sequence_number(sequence);
  out.sim_step(c.sim_step);
  out.estimate_stamp(to_idl_time(c.estimate_stamp));
  out.control_mode(to_idl(o.mode));
  out.controls(to_idl(o.controls));
}

void to_idl(const control::ControlOutput& o, const ControlContext& c, helix::TrackingStatus& out) {
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(c.vehicle_id);
  out.stamp(to_idl_time(c.stamp));
  out.sim_step(c.sim_step);
  out.control_mode(to_idl(o.mode));
  out.mode_request_id(c.mode_request_id);
  out.trajectory_request_id(c.trajectory_request_id);
  out.trajectory_complete(o.trajectory_complete);
  out.outputs(to_idl_outputs(o.y));
  out.outputs_goal(to_idl_outputs(o.y_goal));
  out.output_error(to_idl_outputs(o.y_error));
  out.r_ned_error(to_idl(o.r_ned_error));
  out.r_body_error(to_idl(o.r_body_error));
  out.chi_error(o.chi_error);
  out.closest_index(static_cast<std::uint32_t>(o.closest_index));
  out.nu(o.nu);
  out.goal_t(o.goal_t);
  out.primitive_index(o.primitive_index < 0 ? 0u : static_cast<std::uint32_t>(o.primitive_index));
  out.gain_trim_id(o.gain_trim_id);
  out.load_factor(o.load_factor);
  out.load_factor_goal(o.load_factor_goal);
  out.controls(to_idl(o.controls));
  out.controls_goal(to_idl(o.controls_goal));
  out.compensator_controls(to_idl(o.compensator));
  out.drift_integral_body(to_idl(o.drift_integral));
  out.chi_integral(o.chi_integral);
}

}  // namespace helix::convert
