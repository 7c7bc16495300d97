// The figures of a flight against hand-computed values on synthetic flights: RMS and maximum of
// a known error history, time above n_max by the sample spacing, the cost (63) of a constant
// error, and the run ending at the first sample over a divergence limit.
#include "flight/flight_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace helix::flight {
namespace {

// `n` samples 0.02 s apart, scored, tracking, on the goal.
std::vector<FlightSample> level_flight(int n) {
  std::vector<FlightSample> s(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    FlightSample& x = s[static_cast<std::size_t>(k)];
    x.t = 0.02 * k;
    x.r_ned = x.r_goal = smoother::Vec3d(20.0 * x.t, 0.0, -100.0);
    x.mode = control::ControlMode::kTracking;
    x.scored = true;
  }
  return s;
}

TEST(FlightMetrics, PositionErrorRmsAndMaxOfAKnownHistory) {
  // Error 3-4-5 triangle on half the samples and 0 on the other half: RMS 5/sqrt(2), max 5.
  std::vector<FlightSample> s = level_flight(100);
  for (std::size_t k = 0; k < s.size(); k += 2) s[k].r_ned += smoother::Vec3d(3.0, 4.0, 0.0);
  const FlightMetrics m = measure_flight(s, {});
  EXPECT_NEAR(m.rms_position_error, 5.0 / std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.max_position_error, 5.0);
  EXPECT_EQ(m.steps, 100u);
  EXPECT_FALSE(m.diverged);
}

TEST(FlightMetrics, OnlyScoredSamplesCount) {
  std::vector<FlightSample> s = level_flight(10);
  s[0].scored = false;
  s[0].r_ned.x() += 40.0;  // a lead-in error, not scored and under the divergence limit
  s[0].load_factor = 2.0;
  const FlightMetrics m = measure_flight(s, {});
  EXPECT_EQ(m.steps, 9u);
  EXPECT_DOUBLE_EQ(m.max_position_error, 0.0);
  EXPECT_DOUBLE_EQ(m.max_load_factor, 1.0);
}

TEST(FlightMetrics, TimeAboveNMaxIsTheSampleSpacingSummed) {
  std::vector<FlightSample> s = level_flight(51);                // 1 s
  for (std::size_t k = 10; k < 20; ++k) s[k].load_factor = 1.6;  // 10 samples of 0.02 s
  MetricsOptions o;
  o.n_max = 1.5;
  const FlightMetrics m = measure_flight(s, o);
  EXPECT_NEAR(m.time_above_n_max, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(m.max_load_factor, 1.6);
  EXPECT_NEAR(m.flight_time, 1.0, 1e-12);
}

// The hold after the plan's end lasts as long as its caller lets it (a distributed run: until
// the launcher stops the processes): the flight time ends where the plan was complete.
TEST(FlightMetrics, TheFlightTimeEndsWhenThePlanIsComplete) {
  std::vector<FlightSample> s = level_flight(51);  // 1 s
  for (std::size_t k = 40; k < s.size(); ++k) s[k].trajectory_complete = true;
  const FlightMetrics m = measure_flight(s, {});
  EXPECT_TRUE(m.completed);
  EXPECT_NEAR(m.flight_time, 0.8, 1e-12);
}

TEST(FlightMetrics, CostOfAConstantErrorIsItsWeightedSquare) {
  std::vector<FlightSample> s = level_flight(20);
  MetricsOptions o;
  o.w_y[3] = 100.0;   // p
  o.w_u[1] = 2500.0;  // B1
  for (FlightSample& x : s) {
    x.y(3) = 0.1;
    x.controls.b1 = 0.01;
  }
  const FlightMetrics m = measure_flight(s, o);
  EXPECT_NEAR(m.cost, 100.0 * 0.01 + 2500.0 * 1e-4, 1e-12);
  EXPECT_NEAR(m.rms_output_error[3], 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(m.rms_output_error[0], 0.0);
}

TEST(FlightMetrics, TheRunEndsAtTheFirstDivergence) {
  std::vector<FlightSample> s = level_flight(100);
  s[30].load_factor = 3.6;   // over 3.5
  s[60].r_ned.x() += 100.0;  // after the end: must not count
  const FlightMetrics m = measure_flight(s, {});
  EXPECT_TRUE(m.diverged);
  EXPECT_NE(m.divergence.find("load factor 3.6 at t = 0.6 s"), std::string::npos) << m.divergence;
  EXPECT_EQ(m.steps, 31u);
  EXPECT_NEAR(m.flight_time, 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(m.max_position_error, 0.0);
}

TEST(FlightMetrics, BankPositionAndFailsafeAreDivergences) {
  DivergenceLimits d;
  FlightSample x = level_flight(1)[0];
  EXPECT_EQ(divergence_of(x, d), "");
  x.y(6) = -1.1;  // |phi| > 60 deg
  EXPECT_NE(divergence_of(x, d).find("bank angle"), std::string::npos);
  x.y(6) = 0.0;
  x.r_ned.y() += 51.0;
  EXPECT_NE(divergence_of(x, d).find("position error [m] 51"), std::string::npos);
  x.scored = false;  // not scored: the position is not judged
  EXPECT_EQ(divergence_of(x, d), "");
  x.mode = control::ControlMode::kFailsafe;
  EXPECT_NE(divergence_of(x, d).find("failsafe"), std::string::npos);
}

TEST(FlightMetrics, TruthOutputsOfACoordinatedTurn) {
  // Level, wings banked phi, yawing at Omega: body rates (0, Omega sin phi, Omega cos phi);
  // y's turn rate is the vertical component Omega, the climb rate 0, the speed |v|.
  const double phi = 0.4, omega = 0.2, v = 25.0;
  kinematics::Euler321<double> att;
  att.phi = phi;
  att.psi = 0.3;
  const smoother::Vec3d v_ned(v * std::cos(0.3), v * std::sin(0.3), 0.0);
  const smoother::Vec3d w_body(0.0, omega * std::sin(phi), omega * std::cos(phi));
  const control::OutputVector y = truth_outputs(v_ned, w_body, att);
  EXPECT_NEAR(y(0), v, 1e-12);
  EXPECT_NEAR(y(1), 0.0, 1e-12);
  EXPECT_NEAR(y(2), 0.0, 1e-12);
  EXPECT_NEAR(y(5), omega, 1e-12);
  EXPECT_NEAR(y(6), phi, 1e-12);
}

}  // namespace
}  // namespace helix::flight
