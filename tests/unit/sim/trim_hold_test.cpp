// Started on a trim and fed its trim controls (ideal environment), the simulated helicopter holds
// the trim (eqs 10, 12, 19, 20c): speed, climb rate, turn rate and the helical path, checked
// against the trim's own kinematics computed here by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "kinematics/euler.hpp"
#include "sim/simulator.hpp"
#include "sim_test_support.hpp"

namespace helix::sim {
namespace {

struct Drift {
  double speed = 0.0;      // max | |v| - V |, m/s
  double climb = 0.0;      // max |Vz - Vz_T|, m/s
  double turn_rate = 0.0;  // max |Omega - Omega_T|, rad/s
  double position = 0.0;   // |r(10 s) - r_T(10 s)|, m
};

// Flies the trim for `seconds` in a steady wind: the air-relative motion must be the trim's
// (Galilean invariance) and the path the trim's helix carried along by the wind.
Drift fly_trim(const vehicle::TrimResult& trim, IntegratorMethod method, double seconds,
               const Vec3& wind = Vec3::Zero()) {
  EXPECT_TRUE(trim.ok()) << trim.reason;
  SimConfig config = ideal_config();
  config.integrator.method = method;
  config.wind_ned = wind;
  Simulator sim(test::lynx(), config);
  sim.reset(trim.state, trim.controls);
  const double speed = trim.condition.speed;
  const double omega_t = trim.condition.turn_rate;
  // The trim's velocity in NED at t = 0 and its horizontal part (eq 19).
  const Vec3 v0 = trim.state.alpha() * trim.state.v_body;
  const double chi0 = std::atan2(v0.y(), v0.x());
  const double v_h = std::hypot(v0.x(), v0.y());
  Drift d;
  const int steps = static_cast<int>(std::lround(seconds * config.control_rate_hz));
  for (int k = 0; k < steps; ++k) {
    const StepOutput& out = sim.step(trim.controls);
    EXPECT_TRUE(out.ok()) << out.reason;
    const Truth& t = out.truth;
    const kinematics::Mat3<double> alpha = t.state.alpha();
    d.speed = std::max(d.speed, std::abs(t.airspeed - speed));
    d.climb = std::max(d.climb, std::abs(-(t.velocity_ned - wind).z() - trim.condition.climb_rate));
    d.turn_rate = std::max(d.turn_rate, std::abs((alpha * t.state.omega_body).z() - omega_t));
  }
  // Eq (20c) in closed form: a circle of radius V_h / Omega (a line if Omega = 0) + Vz t.
  const double t = sim.time();
  Vec3 r_ref = trim.state.r_ned + wind * t;
  if (std::abs(omega_t) > 0.0) {
    const double chi = chi0 + omega_t * t;
    r_ref += Vec3(v_h / omega_t * (std::sin(chi) - std::sin(chi0)),
                  v_h / omega_t * (std::cos(chi0) - std::cos(chi)), v0.z() * t);
  } else {
    r_ref += v0 * t;
  }
  d.position = (sim.output().truth.state.r_ned - r_ref).norm();
  std::printf(
      "[ measured ] drift over %.0f s: speed %.2e m/s, climb %.2e m/s, turn %.2e rad/s, "
      "position %.2e m\n",
      t, d.speed, d.climb, d.turn_rate, d.position);
  return d;
}

// Bounds: the trims converge to ~1e-15 m/s^2; with constant inputs the integration error is all
// that can grow (the helicopter is unstable: phugoid, spiral). Measured over 10 s (docs/sim.md):
// speed, climb and turn rate drift ~1e-14, position ~4e-6 m in the turn (CVODE's error on the
// circle). The bounds leave room for a less converged trim (1e-9 residual) and other platforms.
TEST(TrimHold, LevelFlight20msHoldsFor10s) {
  const Drift d = fly_trim(test::level_trim(), IntegratorMethod::kCvodeBdf, 10.0);
  EXPECT_LT(d.speed, 1e-6);
  EXPECT_LT(d.climb, 1e-6);
  EXPECT_LT(d.turn_rate, 1e-7);
  EXPECT_LT(d.position, 1e-3);
}

TEST(TrimHold, LevelTurn20msHoldsFor10s) {
  const Drift d = fly_trim(test::turn_trim(), IntegratorMethod::kCvodeBdf, 10.0);
  EXPECT_LT(d.speed, 1e-6);
  EXPECT_LT(d.climb, 1e-6);
  EXPECT_LT(d.turn_rate, 1e-7);
  EXPECT_LT(d.position, 1e-3);
}

TEST(TrimHold, AdamsAndRk4HoldTheTrimToo) {
  for (const IntegratorMethod m : {IntegratorMethod::kCvodeAdams, IntegratorMethod::kRk4}) {
    const Drift d = fly_trim(test::turn_trim(), m, 10.0);
    EXPECT_LT(d.speed, 1e-6);
    EXPECT_LT(d.turn_rate, 1e-7);
    EXPECT_LT(d.position, 1e-3);
  }
}

// A horizontal wind only (a vertical one moves the vehicle through the ISA density gradient,
// which is not invariant). Here the inertial state is not constant (the wind turns in body axes),
// so the drift measures the integration of the wind terms of dynamics.hpp: ~7e-8 m/s.
TEST(TrimHold, TurnInSteadyWindKeepsTheAirRelativeTrim) {
  const Drift d = fly_trim(test::turn_trim(), IntegratorMethod::kCvodeBdf, 10.0, Vec3(6, -3, 0));
  EXPECT_LT(d.speed, 1e-6);
  EXPECT_LT(d.climb, 1e-6);
  EXPECT_LT(d.turn_rate, 1e-7);
  EXPECT_LT(d.position, 1e-3);
}

}  // namespace
}  // namespace helix::sim
