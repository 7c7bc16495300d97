// The tracking controller in closed loop with the simulator (truth feedback): trim hold from a
// perturbed state converges on every test trim; a straight plan is tracked onto its line by the
// drift compensator; and its contract: no allocation in update(), rate and position limits,
// anti-windup, the failsafe on a stale, invalid or non-finite estimate and on a tracking error,
// the end of the plan, a plan with an unknown or ungained trim refused.
#include "control/tracking_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "allocation_counter.hpp"
#include "control_fixtures.hpp"
#include "flight/closed_loop.hpp"

namespace helix::control {
namespace {

using smoother::Vec3d;

using flight::truth_estimate;
using test::straight_plan;
using test::StraightPlan;

const library::Trim& trim(const std::string& name) { return *test::trims().find_trim(name); }

TEST(TrackingController, TrimHoldConvergesFromAPerturbedStateOnEveryTrim) {
  for (const library::Trim& t : test::trims().trims) {
    sim::Simulator sim(test::lynx(), test::quiet_sim());
    vehicle::State<double> x0 = t.state(100.0);
    x0.v_body += Vec3d(1.5, 0.5, -0.5);
    x0.omega_body += Vec3d(0.03, -0.03, 0.02);
    x0.attitude.phi += 0.05;
    x0.attitude.theta -= 0.03;
    TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
    c.update(truth_estimate(sim.reset(x0, t.controls).truth), 0.0);
    ASSERT_TRUE(c.request_trim_hold(t.id).ok()) << t.name;
    for (int k = 0; k < 3000; ++k) {  // 60 s
      const sim::StepOutput& out = sim.output();
      ASSERT_TRUE(out.ok()) << t.name << ": " << out.reason;
      const ControlOutput& u = c.update(truth_estimate(out.truth), out.time);
      ASSERT_EQ(u.mode, ControlMode::kTrimHold) << t.name;
      sim.step(u.controls);
    }
    const OutputVector e = c.output().y_error;
    double slowest = -INFINITY;
    for (const auto& l : test::gains().find(t.id)->closed_loop)
      slowest = std::max(slowest, l.real());
    std::printf(
        "%-20s slowest closed-loop eigenvalue %.4f 1/s, errors after 60 s: %.1e %.1e %.1e\n",
        t.name.c_str(), slowest, e(0), e(1), e(2));
    // A climbing or descending trim is exact only at its altitude (100 m); 60 s later the air
    // density differs by 1.4 % and the regulator (no integral action) settles 0.1 m/s off.
    const double tolerance = t.is_level() ? 0.05 : 0.15;
    EXPECT_LT(std::abs(e(0)), tolerance) << t.name << " speed";
    EXPECT_LT(std::abs(e(1)), tolerance) << t.name << " v_y";
    EXPECT_LT(std::abs(e(2)), tolerance) << t.name << " climb";
    for (int i = 3; i < 6; ++i) EXPECT_LT(std::abs(e(i)), 2e-3) << t.name << " rate " << i;
    for (int i = 6; i < 8; ++i) EXPECT_LT(std::abs(e(i)), 2e-3) << t.name << " angle " << i;
  }
}

TEST(TrackingController, DriftCompensatorBringsTheVehicleOntoAStraightPlan) {
  const library::Trim& t = trim("level_20");
  const StraightPlan plan = straight_plan(t, 120.0);
  sim::Simulator sim(test::lynx(), test::quiet_sim());
  vehicle::State<double> x0 = t.state(100.0);
  x0.r_ned += Vec3d(0.0, 8.0, 4.0);  // 8 m right of the line, 4 m below it
  TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
  ASSERT_TRUE(c.set_plan(plan.samples, plan.primitives).ok());
  c.update(truth_estimate(sim.reset(x0, t.controls).truth), 0.0);
  ASSERT_TRUE(c.request_tracking().ok());
  double first = 0.0;
  for (int k = 0; k < 5000; ++k) {  // 100 s
    const sim::StepOutput& out = sim.output();
    const ControlOutput& u = c.update(truth_estimate(out.truth), out.time);
    ASSERT_EQ(u.mode, ControlMode::kTracking) << u.status.reason.data();
    if (k == 0) first = u.r_ned_error.norm();
    sim.step(u.controls);
  }
  EXPECT_NEAR(first, std::hypot(8.0, 4.0), 0.1);
  EXPECT_LT(c.output().r_ned_error.norm(), 1.0);
  EXPECT_LT(std::abs(c.output().chi_error), 0.01);
}

// A restarted controller (issue 14: kill -9, restart, resume on request) is a new controller that
// gets the durable plan and the current estimate mid-flight: tracking engages at the closest point
// of the plan (60 s along it here), not at its start 1200 m behind, and holds the vehicle on it.
TEST(TrackingController, ARestartedControllerResumesAtTheClosestPoint) {
  const library::Trim& t = trim("level_20");
  const StraightPlan plan = straight_plan(t, 120.0);
  sim::Simulator sim(test::lynx(), test::quiet_sim());
  vehicle::State<double> x0 = t.state(100.0);
  x0.r_ned += t.v_ned() * 60.0 + Vec3d(0.0, 3.0, 0.0);  // 60 s along, 3 m right of the line
  TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
  ASSERT_TRUE(c.set_plan(plan.samples, plan.primitives).ok());
  c.update(truth_estimate(sim.reset(x0, t.controls).truth), 0.0);
  ASSERT_TRUE(c.request_tracking().ok());
  const ControlOutput& first = c.update(truth_estimate(sim.output().truth), 0.0);
  EXPECT_NEAR(static_cast<double>(first.closest_index), 600.0, 1.0);
  EXPECT_NEAR(first.r_ned_error.norm(), 3.0, 0.1);
  for (int k = 0; k < 1500; ++k) {  // 30 s
    const sim::StepOutput& out = sim.output();
    const ControlOutput& u = c.update(truth_estimate(out.truth), out.time);
    ASSERT_EQ(u.mode, ControlMode::kTracking) << u.status.reason.data();
    sim.step(u.controls);
  }
  EXPECT_NEAR(static_cast<double>(c.output().closest_index), 900.0, 3.0);  // 90 s along
  EXPECT_LT(c.output().r_ned_error.norm(), 1.5);
}

TEST(TrackingController, UpdateAllocatesNothing) {
  const library::Trim& t = trim("level_20");
  const StraightPlan plan = straight_plan(t, 60.0);
  sim::Simulator sim(test::lynx(), test::quiet_sim());
  TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
  ASSERT_TRUE(c.set_plan(plan.samples, plan.primitives).ok());
  c.update(truth_estimate(sim.reset(t.state(100.0), t.controls).truth), 0.0);
  ASSERT_TRUE(c.request_tracking().ok());
  std::vector<VehicleEstimate> estimates;
  for (int k = 0; k < 500; ++k) {
    estimates.push_back(truth_estimate(sim.output().truth));
    sim.step(c.update(estimates.back(), sim.output().time).controls);
  }
  const long before = helix::test::allocation_count();
  for (const VehicleEstimate& e : estimates) c.update(e, e.t);
  EXPECT_EQ(helix::test::allocation_count(), before);
}

TEST(TrackingController, CommandsRespectRateAndPositionLimits) {
  const library::Trim& t = trim("level_20");
  TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
  VehicleEstimate e = truth_estimate(sim::Truth{});
  e.attitude = t.attitude;
  e.v_ned = t.v_ned();
  c.update(e, 0.0);
  ASSERT_TRUE(c.request_trim_hold(t.id).ok());
  vehicle::Controls<double> last = c.update(e, 0.0).controls;
  // A large error (20 m/s too slow, 0.5 rad of roll) asks for a big correction at once.
  e.v_ned *= 0.0;
  e.attitude.phi = 0.5;
  bool limited = false;
  for (int k = 1; k <= 200; ++k) {
    e.t = 0.02 * k;
    const ControlOutput& u = c.update(e, e.t);
    const double d[4] = {u.controls.a1 - last.a1, u.controls.b1 - last.b1,
                         u.controls.theta0_mr - last.theta0_mr,
                         u.controls.theta0_tr - last.theta0_tr};
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_LE(std::abs(d[i]), c.config().rate_limits[i] * 0.02 + 1e-12) << k << " " << i;
    }
    const double v[4] = {u.controls.a1, u.controls.b1, u.controls.theta0_mr, u.controls.theta0_tr};
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_GE(v[i], test::lynx().limits.min[i]);
      EXPECT_LE(v[i], test::lynx().limits.max[i]);
    }
    limited = limited || u.limited;
    last = u.controls;
  }
  EXPECT_TRUE(limited);
}

TEST(TrackingController, CompensatorIntegratorStopsAtItsBound) {
  // The vehicle held 10 m right of a straight plan (synthetic estimates on the plan's speed):
  // the A1 correction reaches its bound and its integrator stops growing there.
  const library::Trim& t = trim("level_20");
  const StraightPlan plan = straight_plan(t, 200.0);
  TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
  ASSERT_TRUE(c.set_plan(plan.samples, plan.primitives).ok());
  auto at = [&](double time) {
    VehicleEstimate e;
    e.t = time;
    e.v_ned = t.v_ned();
    e.r_ned = Vec3d(0, 0, -100.0) + e.v_ned * time + Vec3d(0.0, 10.0, 0.0);
    e.omega_body = t.omega_body;
    e.attitude = t.attitude;
    e.valid = true;
    return e;
  };
  c.update(at(0.0), 0.0);
  ASSERT_TRUE(c.request_tracking().ok());
  const CompensatorGains& g = test::gains().compensator;
  double integral_at_bound = NAN;
  for (int k = 0; k <= 150 * 50; ++k) {
    const ControlOutput& u = c.update(at(0.02 * k), 0.02 * k);
    ASSERT_EQ(u.mode, ControlMode::kTracking);
    if (std::isnan(integral_at_bound) && std::abs(u.compensator.a1) >= g.max_correction[1]) {
      integral_at_bound = u.drift_integral.y();
    }
  }
  ASSERT_FALSE(std::isnan(integral_at_bound)) << "the correction never reached its bound";
  EXPECT_NEAR(std::abs(c.output().compensator.a1), g.max_correction[1], 1e-15);
  // (kp e + ki I) at the bound: the integrator stayed where the bound was reached.
  EXPECT_LE(std::abs(c.output().drift_integral.y()), std::abs(integral_at_bound) + 10.0 * 1.0);
  EXPECT_LE(g.ki[1] * std::abs(c.output().drift_integral.y()),
            g.max_correction[1] + g.ki[1] * 10.0 * g.period);
}

TEST(TrackingController, FailsafeOnStaleInvalidOrNonFiniteEstimates) {
  const library::Trim& t = trim("level_20");
  auto engaged = [&](TrackingController& c) {
    VehicleEstimate e;
    e.v_ned = t.v_ned();
    e.attitude = t.attitude;
    e.omega_body = t.omega_body;
    e.valid = true;
    c.update(e, 0.0);
    EXPECT_TRUE(c.request_trim_hold(t.id).ok());
    return e;
  };
  {  // stale: the estimate of t = 0 at now = 0.06 (3 periods)
    TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
    const VehicleEstimate e = engaged(c);
    EXPECT_EQ(c.update(e, 0.04).mode, ControlMode::kTrimHold);  // 2 periods: still fresh
    EXPECT_EQ(c.update(e, 0.06).mode, ControlMode::kFailsafe);
    EXPECT_EQ(c.output().status.error, ControlError::kStaleEstimate);
    // The failsafe holds a level trim's controls while the estimate is unusable.
    const vehicle::Controls<double>& u = c.output().controls;
    EXPECT_TRUE(std::isfinite(u.a1) && std::isfinite(u.theta0_tr));
    // A fresh estimate does not leave the failsafe; a request does.
    VehicleEstimate fresh = e;
    fresh.t = 0.08;
    EXPECT_EQ(c.update(fresh, 0.08).mode, ControlMode::kFailsafe);
    ModeRequest hold;
    hold.mode = ControlMode::kTrimHold;
    hold.trim_id = t.id;
    EXPECT_TRUE(c.request(hold).ok());
    // The output echoed at once (the service publishes it with the request's id) says the mode
    // the request left; it said FAILSAFE until the next period, and `helix control hold` took it
    // for a refusal (found by the estimator-restart integration test).
    EXPECT_EQ(c.output().mode, ControlMode::kTrimHold);
    EXPECT_EQ(c.update(fresh, 0.08).mode, ControlMode::kTrimHold);
  }
  {  // the estimator says the estimate is unusable
    TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
    VehicleEstimate e = engaged(c);
    e.valid = false;
    e.t = 0.02;
    EXPECT_EQ(c.update(e, 0.02).mode, ControlMode::kFailsafe);
    EXPECT_EQ(c.output().status.error, ControlError::kNoEstimate);
  }
  {  // NaN never reaches the command
    TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
    VehicleEstimate e = engaged(c);
    e.t = 0.02;
    e.v_ned.x() = NAN;
    const ControlOutput& u = c.update(e, 0.02);
    EXPECT_EQ(u.mode, ControlMode::kFailsafe);
    EXPECT_EQ(u.status.error, ControlError::kBadEstimate);
    EXPECT_TRUE(std::isfinite(u.controls.a1) && std::isfinite(u.controls.b1) &&
                std::isfinite(u.controls.theta0_mr) && std::isfinite(u.controls.theta0_tr));
  }
}

TEST(TrackingController, FailsafeOnTrackingErrorAndHoldAtTheEnd) {
  const library::Trim& t = trim("level_20");
  const StraightPlan plan = straight_plan(t, 10.0);
  TrackingController c(test::lynx(), test::trims(), test::gains(), ControllerConfig{});
  ASSERT_TRUE(c.set_plan(plan.samples, plan.primitives).ok());
  VehicleEstimate e;
  e.v_ned = t.v_ned();
  e.attitude = t.attitude;
  e.r_ned = plan.samples[0].r_ned;
  e.valid = true;
  c.update(e, 0.0);
  ASSERT_TRUE(c.request_tracking().ok());
  e.t = 0.02;
  e.r_ned = plan.samples[50].r_ned;  // on the plan, half way
  EXPECT_EQ(c.update(e, 0.02).mode, ControlMode::kTracking);
  e.t = 0.04;
  e.r_ned = plan.samples.back().r_ned + Vec3d(5.0, 0.0, 0.0);  // beyond the end
  const ControlOutput& end = c.update(e, 0.04);
  EXPECT_TRUE(end.trajectory_complete);
  EXPECT_EQ(end.mode, ControlMode::kTrimHold);
  EXPECT_EQ(end.gain_trim_id, t.id);
  // 60 m off the plan: beyond max_position_error (50 m).
  ASSERT_TRUE(c.request_tracking().ok());
  e.t = 0.06;
  e.r_ned = plan.samples[50].r_ned + Vec3d(0.0, 60.0, 0.0);
  EXPECT_EQ(c.update(e, 0.06).mode, ControlMode::kFailsafe);
  EXPECT_EQ(c.output().status.error, ControlError::kTrackingError);
}

TEST(TrackingController, PlansWithoutGainsOrMalformedAreRefused) {
  GainSchedule partial = test::gains();
  const library::Trim& t = trim("level_30");
  for (TrimGain& g : partial.gains) {
    if (g.trim_id == t.id) {
      g.status = OutputFeedbackResult::Status::kStalled;
      g.reason = "test: no gain";
    }
  }
  TrackingController c(test::lynx(), test::trims(), partial, ControllerConfig{});
  const StraightPlan plan = straight_plan(t, 10.0);
  const ControlStatus s = c.set_plan(plan.samples, plan.primitives);
  EXPECT_EQ(s.error, ControlError::kNoGain);
  EXPECT_NE(std::string(s.reason.data()).find("level_30"), std::string::npos) << s.reason.data();
  EXPECT_FALSE(c.has_plan());
  StraightPlan bad = straight_plan(trim("level_20"), 10.0);
  bad.samples[3].r_ned.x() = NAN;
  EXPECT_EQ(c.set_plan(bad.samples, bad.primitives).error, ControlError::kBadPlan);
  bad = straight_plan(trim("level_20"), 10.0);
  bad.samples[3].primitive = 7;
  EXPECT_EQ(c.set_plan(bad.samples, bad.primitives).error, ControlError::kBadPlan);
  EXPECT_EQ(c.request_tracking().error, ControlError::kNoEstimate);
}

}  // namespace
}  // namespace helix::control
