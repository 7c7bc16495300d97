// Truth outputs against kinematic identities: in a trim (v, omega constant in B) eq (1a) gives
// the specific force s_aero/m = omega x v - g alpha^T e3, and the velocity NED is alpha v; a run
// that leaves the model's domain stops with a reason instead of crashing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "kinematics/euler.hpp"
#include "sim/simulator.hpp"
#include "sim_test_support.hpp"

namespace helix::sim {
namespace {

void check_specific_force(const vehicle::TrimResult& trim) {
  Simulator sim(test::lynx(), ideal_config());
  sim.reset(trim.state, trim.controls);
  const Truth& t = sim.step(trim.controls).truth;
  const kinematics::Mat3<double> alpha = t.state.alpha();
  const Vec3 g_body = alpha.transpose() * Vec3(0.0, 0.0, vehicle::kStandardGravity);
  const Vec3 expected = t.state.omega_body.cross(t.state.v_body) - g_body;
  EXPECT_LT((t.specific_force_body - expected).norm(), 1e-8);
  EXPECT_LT((t.velocity_ned - alpha * t.state.v_body).norm(), 1e-12);
  EXPECT_NEAR(t.load_factor, expected.norm() / vehicle::kStandardGravity, 1e-9);
  // The IMU of the ideal configuration reads the truth.
  EXPECT_EQ(sim.output().sensors.imu.specific_force_body, t.specific_force_body);
}

TEST(Truth, SpecificForceInLevelFlightIsMinusGravity) { check_specific_force(test::level_trim()); }

TEST(Truth, SpecificForceInATurnIncludesTheCentripetalTerm) {
  check_specific_force(test::turn_trim());
}

// Leaving the model's domain: a pitch rate carrying theta past the Euler singularity guard, and
// a non-finite state (as a diverged run would reach) stop the run with a reason, without a
// crash; the run stays stopped until reset() and then recovers.
TEST(Truth, LeavingTheDomainStopsTheRunWithAReason) {
  Simulator sim(test::lynx(), ideal_config());
  const vehicle::TrimResult& trim = test::level_trim();
  vehicle::State<double> steep = trim.state;
  steep.attitude.theta = 1.49;
  steep.omega_body = Vec3(0.0, 2.0, 0.0);
  sim.reset(steep, trim.controls);
  bool stopped = false;
  for (int k = 0; k < 10 && !stopped; ++k) stopped = !sim.step(trim.controls).ok();
  ASSERT_TRUE(stopped);
  EXPECT_NE(sim.output().reason.find("pitch"), std::string::npos) << sim.output().reason;
  const std::uint64_t k = sim.step_index();
  EXPECT_FALSE(sim.step(trim.controls).ok());
  EXPECT_EQ(sim.step_index(), k);

  vehicle::State<double> broken = trim.state;
  broken.v_body.x() = std::numeric_limits<double>::quiet_NaN();
  sim.reset(broken, trim.controls);
  EXPECT_FALSE(sim.step(trim.controls).ok());
  EXPECT_NE(sim.output().reason.find("cvode"), std::string::npos) << sim.output().reason;

  sim.reset(trim.state, trim.controls);
  EXPECT_TRUE(sim.step(trim.controls).ok());
}

}  // namespace
}  // namespace helix::sim
