// The controller's topics (control.idl) <-> libcore/control: every field of the state fed back,
// of the mode request, of the actuator command and of the tracking status carried with its own
// distinct value; the estimate usable exactly on VALID and DEGRADED; bad requests refused.
#include "control_convert.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "common_convert.hpp"
#include "distinct.hpp"

namespace helix::convert::test {
namespace {

namespace ctl = helix::control;

TEST(ControlConvert, TheEstimateFedBackAndItsValidity) {
  Distinct d;
  helix::StateEstimate e;
  e.stamp(to_idl_time(12.375));
  e.r_ned(to_idl(d.vec3()));
  e.v_ned(to_idl(d.vec3()));
  e.v_body(to_idl(d.vec3()));
  e.omega_body(to_idl(d.vec3()));
  e.attitude(to_idl(d.attitude()));
  e.load_factor(d.value());
  const std::pair<helix::EstimatorStatus, bool> statuses[] = {
      {helix::ESTIMATOR_STATUS_INITIALIZING, false},
      {helix::ESTIMATOR_STATUS_VALID, true},
      {helix::ESTIMATOR_STATUS_DEGRADED, true},
      {helix::ESTIMATOR_STATUS_INVALID, false}};
  for (const auto& [status, valid] : statuses) {
    e.status(status);
    const ctl::VehicleEstimate c = to_control(e);
    EXPECT_EQ(c.valid, valid) << static_cast<int>(status);
    EXPECT_EQ(c.t, 12.375);
    expect_same(c.r_ned, from_idl(e.r_ned()), "r_ned");
    expect_same(c.v_ned, from_idl(e.v_ned()), "v_ned");
    expect_same(c.omega_body, from_idl(e.omega_body()), "omega_body");
    expect_same(c.attitude, from_idl(e.attitude()), "attitude");
    EXPECT_EQ(c.load_factor, e.load_factor());
  }
}

TEST(ControlConvert, TheTruthIsAValidEstimate) {
  Distinct d;
  helix::VehicleState s;
  s.stamp(to_idl_time(-0.25));
  s.r_ned(to_idl(d.vec3()));
  s.v_ned(to_idl(d.vec3()));
  s.v_body(to_idl(d.vec3()));
  s.omega_body(to_idl(d.vec3()));
  s.attitude(to_idl(d.attitude()));
  s.load_factor(d.value());
  const ctl::VehicleEstimate c = to_control(s);
  EXPECT_TRUE(c.valid);
  EXPECT_EQ(c.t, -0.25);
  expect_same(c.r_ned, from_idl(s.r_ned()), "r_ned");
  expect_same(c.v_ned, from_idl(s.v_ned()), "v_ned");
  expect_same(c.omega_body, from_idl(s.omega_body()), "omega_body");
  expect_same(c.attitude, from_idl(s.attitude()), "attitude");
  EXPECT_EQ(c.load_factor, s.load_factor());
}

TEST(ControlConvert, ModeRequestsAndTheirRefusals) {
  Distinct d;
  const std::pair<helix::ControlMode, ctl::ControlMode> modes[] = {
      {helix::CONTROL_MODE_IDLE, ctl::ControlMode::kIdle},
      {helix::CONTROL_MODE_MANUAL, ctl::ControlMode::kManual},
      {helix::CONTROL_MODE_TRIM_HOLD, ctl::ControlMode::kTrimHold},
      {helix::CONTROL_MODE_TRACKING, ctl::ControlMode::kTracking},
      {helix::CONTROL_MODE_FAILSAFE, ctl::ControlMode::kFailsafe}};
  for (const auto& [idl, core] : modes) {
    helix::ControlModeRequest r;
    r.schema_version(helix::SCHEMA_VERSION);
    r.request_id(d.id());
    r.control_mode(idl);
    r.trim_id(d.id());
    r.manual_controls(to_idl(d.controls()));
    const ctl::ModeRequest m = from_idl(r);
    EXPECT_EQ(m.mode, core);
    EXPECT_EQ(to_idl(core), idl);
    EXPECT_EQ(m.trim_id, r.trim_id());
    expect_same(m.manual, from_idl(r.manual_controls()), "manual");
  }
  helix::ControlModeRequest r;
  r.schema_version(helix::SCHEMA_VERSION + 1);
  r.request_id(3);
  EXPECT_THROW(from_idl(r), std::invalid_argument);
  r.schema_version(helix::SCHEMA_VERSION);
  r.request_id(helix::NO_ID);
  try {
    from_idl(r);
    ADD_FAILURE() << "request_id NO_ID accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("request_id"), std::string::npos) << e.what();
  }
}

ctl::OutputVector distinct_outputs(Distinct& d) {
  ctl::OutputVector y;
  for (int i = 0; i < ctl::kOutputs; ++i) y(i) = d.value();
  return y;
}

void expect_outputs(const helix::TrackingOutputs& a, const ctl::OutputVector& y, const char* what) {
  EXPECT_EQ(a.speed(), y(0)) << what;
  EXPECT_EQ(a.v_body_y(), y(1)) << what;
  EXPECT_EQ(a.climb_rate(), y(2)) << what;
  EXPECT_EQ(a.p(), y(3)) << what;
  EXPECT_EQ(a.q(), y(4)) << what;
  EXPECT_EQ(a.turn_rate(), y(5)) << what;
  EXPECT_EQ(a.phi(), y(6)) << what;
  EXPECT_EQ(a.theta(), y(7)) << what;
  EXPECT_EQ(from_idl(a), y) << what;
}

TEST(ControlConvert, EveryFieldOfTheCommandAndTheStatus) {
  Distinct d;
  ctl::ControlOutput o;
  o.mode = ctl::ControlMode::kTracking;
  o.controls = d.controls();
  o.controls_goal = d.controls();
  o.compensator = d.controls();
  o.y = distinct_outputs(d);
  o.y_goal = distinct_outputs(d);
  o.y_error = distinct_outputs(d);
  o.r_ned_error = d.vec3();
  o.r_body_error = d.vec3();
  o.chi_error = d.value();
  o.closest_index = d.id();
  o.nu = d.value();
  o.goal_t = d.value();
  o.primitive_index = static_cast<int>(d.id());
  o.gain_trim_id = d.id();
  o.load_factor = d.value();
  o.load_factor_goal = d.value();
  o.trajectory_complete = true;
  o.drift_integral = d.vec3();
  o.chi_integral = d.value();
  ControlContext c;
  c.vehicle_id = "lynx-7";
  c.stamp = 40.125;
  c.sim_step = 2006;
  c.estimate_stamp = 40.0625;
  c.mode_request_id = d.id();
  c.trajectory_request_id = d.id();

  helix::ActuatorCommand cmd;
  to_idl(o, c, 77, cmd);
  EXPECT_EQ(cmd.schema_version(), helix::SCHEMA_VERSION);
  EXPECT_EQ(cmd.vehicle_id().to_string(), "lynx-7");
  EXPECT_EQ(from_idl_time(cmd.stamp()), 40.125);
  EXPECT_EQ(cmd.sequence_number(), 77u);
  EXPECT_EQ(cmd.sim_step(), 2006u);
  EXPECT_EQ(from_idl_time(cmd.estimate_stamp()), 40.0625);
  EXPECT_EQ(cmd.control_mode(), helix::CONTROL_MODE_TRACKING);
  expect_same(from_idl(cmd.controls()), o.controls, "controls");

  helix::TrackingStatus s;
  to_idl(o, c, s);
  EXPECT_EQ(s.schema_version(), helix::SCHEMA_VERSION);
  EXPECT_EQ(s.vehicle_id().to_string(), "lynx-7");
  EXPECT_EQ(from_idl_time(s.stamp()), 40.125);
  EXPECT_EQ(s.sim_step(), 2006u);
  EXPECT_EQ(s.control_mode(), helix::CONTROL_MODE_TRACKING);
  EXPECT_EQ(s.mode_request_id(), c.mode_request_id);
  EXPECT_EQ(s.trajectory_request_id(), c.trajectory_request_id);
  EXPECT_TRUE(s.trajectory_complete());
  expect_outputs(s.outputs(), o.y, "outputs");
  expect_outputs(s.outputs_goal(), o.y_goal, "outputs_goal");
  expect_outputs(s.output_error(), o.y_error, "output_error");
  expect_same(from_idl(s.r_ned_error()), o.r_ned_error, "r_ned_error");
  expect_same(from_idl(s.r_body_error()), o.r_body_error, "r_body_error");
  EXPECT_EQ(s.chi_error(), o.chi_error);
  EXPECT_EQ(s.closest_index(), o.closest_index);
  EXPECT_EQ(s.nu(), o.nu);
  EXPECT_EQ(s.goal_t(), o.goal_t);
  EXPECT_EQ(s.primitive_index(), static_cast<std::uint32_t>(o.primitive_index));
  EXPECT_EQ(s.gain_trim_id(), o.gain_trim_id);
  EXPECT_EQ(s.load_factor(), o.load_factor);
  EXPECT_EQ(s.load_factor_goal(), o.load_factor_goal);
  expect_same(from_idl(s.controls()), o.controls, "controls");
  expect_same(from_idl(s.controls_goal()), o.controls_goal, "controls_goal");
  expect_same(from_idl(s.compensator_controls()), o.compensator, "compensator_controls");
  expect_same(from_idl(s.drift_integral_body()), o.drift_integral, "drift_integral_body");
  EXPECT_EQ(s.chi_integral(), o.chi_integral);
}

}  // namespace
}  // namespace helix::convert::test
