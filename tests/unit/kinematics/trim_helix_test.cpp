// Tests of the trim trajectory, eqs (12), (16)-(20c), against an RK4 integration of the
// kinematics (2)-(3) with constant body velocity and angular velocity.
#include "kinematics/trim_helix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "kinematics/angle.hpp"
#include "reference.hpp"

namespace helix::kinematics {
namespace {

using test::kEps;
using test::Mat3d;
using test::max_abs_difference;
using test::RigidBodyState;
using test::Vec3d;

struct TrimCase {
  std::string name;
  double yaw, pitch, roll;  // attitude at t = 0 [rad], built from AngleAxis
  Vec3d v_ned_0;            // inertial velocity at t = 0 [m/s]
  double turn_rate;         // [rad/s]
};

// A trim: attitude from elementary AngleAxis rotations, body velocity from v_E(0) = alpha_0 v_B.
TrimHelix<double> make_trim(const TrimCase& c) {
  TrimHelix<double> trim;
  trim.alpha_0 =
      (Eigen::AngleAxisd(c.yaw, Vec3d::UnitZ()) * Eigen::AngleAxisd(c.pitch, Vec3d::UnitY()) *
       Eigen::AngleAxisd(c.roll, Vec3d::UnitX()))
          .toRotationMatrix();
  trim.v_body = trim.alpha_0.transpose() * c.v_ned_0;
  trim.turn_rate = c.turn_rate;
  trim.r_ned_0 = Vec3d(120.0, -45.0, -300.0);
  return trim;
}

std::vector<TrimCase> trim_cases() {
  return {
      {"level", 0.0, 0.05, 0.0, Vec3d(20.0, 0.0, 0.0), 0.0},
      {"climbing", 0.0, 0.12, 0.0, Vec3d(25.0, 0.0, -3.0), 0.0},
      {"descending_heading_east", kPi / 2, -0.02, 0.01, Vec3d(0.0, 30.0, 2.0), 0.0},
      {"right_turn", 0.0, 0.03, 0.4, Vec3d(30.0, 0.0, 0.0), 0.3},
      {"left_climbing_turn", 0.0, 0.1, -0.3, Vec3d(15.0, 0.0, -2.0), -0.25},
      {"tight_descending_turn_with_sideslip", 0.7, -0.05, 0.6, Vec3d(8.0, 6.0, 4.0), 1.2},
      {"hover_turn", 0.2, 0.02, -0.01, Vec3d(0.0, 0.0, 0.0), 0.5},
  };
}

// Integrates (2)-(3) from the trim's initial state over [0, 20 s], keeping a sample each second.
std::vector<RigidBodyState> integrate(const TrimHelix<double>& trim, const Vec3d& omega_body,
                                      double dt) {
  std::vector<RigidBodyState> samples;
  RigidBodyState s{trim.r_ned_0, trim.alpha_0};
  samples.push_back(s);
  const int steps_per_second = static_cast<int>(std::lround(1.0 / dt));
  for (int second = 1; second <= 20; ++second) {
    for (int i = 0; i < steps_per_second; ++i) {
      s = test::rk4_step(s, trim.v_body, omega_body, dt);
    }
    samples.push_back(s);
  }
  return samples;
}

TEST(TrimHelix, AngularVelocityIsTheTurnRateAboutTheVertical) {
  for (const TrimCase& c : trim_cases()) {
    const TrimHelix<double> trim = make_trim(c);
    // (24d): alpha_T omega_T^B = omega_T e3.
    EXPECT_LE((trim.alpha_0 * trim.omega_body() - Vec3d(0, 0, c.turn_rate)).norm(), 4.0 * kEps)
        << c.name;
  }
}

TEST(TrimHelix, ClosedFormEqualsIntegratedKinematics) {
  for (const TrimCase& c : trim_cases()) {
    const TrimHelix<double> trim = make_trim(c);
    // omega_body from its definition (24d), alpha_0 omega_body = omega_T e3, solved directly.
    const Vec3d omega_body = trim.alpha_0.partialPivLu().solve(Vec3d(0, 0, c.turn_rate));
    const std::vector<RigidBodyState> fine = integrate(trim, omega_body, 1e-3);
    const std::vector<RigidBodyState> coarse = integrate(trim, omega_body, 2e-3);
    const double speed = c.v_ned_0.norm();
    for (int second = 1; second <= 20; ++second) {
      const double t = second;
      const RigidBodyState& s = fine[second];
      const double length = std::max(speed * t, 1.0);
      // Error budget: RK4 is fourth order, so the dt = 1e-3 run errs by about 1/15 of its
      // difference from the dt = 2e-3 run; require that well below the 1e-9 tolerance.
      ASSERT_LE((coarse[second].r_ned - s.r_ned).norm(), 1e-10 * length) << c.name;
      ASSERT_LE(max_abs_difference(coarse[second].alpha, s.alpha), 1e-10) << c.name;

      EXPECT_LE((trim.position_ned_at(t) - s.r_ned).norm(), 1e-9 * length) << c.name << " " << t;
      EXPECT_LE((trim.velocity_ned_at(t) - s.alpha * trim.v_body).norm(),
                1e-9 * std::max(speed, 1.0))
          << c.name << " " << t;
      EXPECT_LE(max_abs_difference(trim.attitude_at(t), s.alpha), 1e-9) << c.name << " " << t;
    }
  }
}

TEST(TrimHelix, FullTurnReturnsOverTheStartShiftedByTheVerticalSpeed) {
  // A constant-pitch helix about e3, eq (20c): after 2 pi / |omega_T| the horizontal position
  // and the heading repeat and the altitude has changed by V_z t.
  for (const TrimCase& c : trim_cases()) {
    if (c.turn_rate == 0.0) {
      continue;
    }
    const TrimHelix<double> trim = make_trim(c);
    const double period = kTwoPi / std::abs(c.turn_rate);
    const Vec3d expected = trim.r_ned_0 + Vec3d(0, 0, c.v_ned_0.z() * period);
    EXPECT_LE((trim.position_ned_at(period) - expected).norm(), 1e-12 * (1.0 + trim.r_ned_0.norm()))
        << c.name;
    EXPECT_LE(max_abs_difference(trim.attitude_at(period), trim.alpha_0), 1e-14) << c.name;
  }
}

TEST(TrimHelix, StraightTrimMovesAlongItsInitialVelocity) {
  for (const TrimCase& c : trim_cases()) {
    if (c.turn_rate != 0.0) {
      continue;
    }
    const TrimHelix<double> trim = make_trim(c);
    for (double t : {0.0, 1e-9, 0.5, 7.0, 100.0}) {
      EXPECT_LE((trim.position_ned_at(t) - (trim.r_ned_0 + c.v_ned_0 * t)).norm(),
                4.0 * kEps * (trim.r_ned_0.norm() + c.v_ned_0.norm() * t))
          << c.name << " " << t;
      EXPECT_LE((trim.velocity_ned_at(t) - c.v_ned_0).norm(), 8.0 * kEps * c.v_ned_0.norm());
    }
  }
}

TEST(TrimHelix, RightTurnTurnsTheVelocityFromNorthTowardsEast) {
  TrimHelix<double> trim;
  trim.v_body = Vec3d(20.0, 0.0, 0.0);
  trim.turn_rate = 0.1;
  const Vec3d v = trim.velocity_ned_at(1.0);
  EXPECT_GT(v.y(), 0.0);
  EXPECT_NEAR(std::atan2(v.y(), v.x()), 0.1, 4.0 * kEps);
  EXPECT_GT(trim.position_ned_at(5.0).y(), 0.0);
}

TEST(TrimHelix, DefaultIsAtRestAtTheOrigin) {
  const TrimHelix<double> trim;
  EXPECT_EQ(trim.position_ned_at(3.0), Vec3d::Zero());
  EXPECT_EQ(trim.attitude_at(3.0), Mat3d::Identity());
  EXPECT_EQ(trim.omega_body(), Vec3d::Zero());
}

}  // namespace
}  // namespace helix::kinematics
