// Tests of the Euler 3-2-1 attitude and rates (24), (26e) against elementary rotations and
// finite differences of eq (3).
#include "kinematics/euler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kinematics/angle.hpp"
#include "reference.hpp"

namespace helix::kinematics {
namespace {

using test::kEps;
using test::Mat3d;
using test::max_abs_difference;
using test::Vec3d;

// The elementary rotations, written out independently of the library.
Mat3d about_e3(double a) {
  Mat3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}
Mat3d about_e2(double a) {
  Mat3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Mat3d about_e1(double a) {
  Mat3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}

Euler321<double> random_euler(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  std::uniform_real_distribution<double> pitch(-0.499 * kPi, 0.499 * kPi);
  return {yaw(rng), pitch(rng), yaw(rng)};
}

Euler321<double> advanced(const Euler321<double>& e, const Vec3d& rates, double t) {
  return {e.psi + rates(0) * t, e.theta + rates(1) * t, e.phi + rates(2) * t};
}

// d alpha/dt along e(t) = e + rates t at t = 0, by the fourth-order central difference: truncation
// about h^4 |rates|^5 / 30, 5e-9 at h = 1e-3 for the fastest rates drawn (|rates| near 11 rad/s at
// theta = 72 deg), 2e-11 at h = 2.5e-4, where rounding stays near 1e-12.
Mat3d dcm_time_derivative(const Euler321<double>& e, const Vec3d& rates) {
  const double h = 2.5e-4;
  return (8.0 * (dcm_from_euler321(advanced(e, rates, h)) -
                 dcm_from_euler321(advanced(e, rates, -h))) -
          (dcm_from_euler321(advanced(e, rates, 2.0 * h)) -
           dcm_from_euler321(advanced(e, rates, -2.0 * h)))) /
         (12.0 * h);
}

TEST(DcmFromEuler321, IsTheProductOfElementaryRotations) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 500; ++i) {
    const Euler321<double> e = random_euler(rng);
    const Mat3d reference = about_e3(e.psi) * about_e2(e.theta) * about_e1(e.phi);
    const Mat3d alpha = dcm_from_euler321(e);
    EXPECT_LE(max_abs_difference(alpha, reference), 4.0 * kEps);
    const Mat3d angle_axes =
        (Eigen::AngleAxisd(e.psi, Vec3d::UnitZ()) * Eigen::AngleAxisd(e.theta, Vec3d::UnitY()) *
         Eigen::AngleAxisd(e.phi, Vec3d::UnitX()))
            .toRotationMatrix();
    EXPECT_LE(max_abs_difference(alpha, angle_axes), 8.0 * kEps);
    EXPECT_NEAR(alpha(2, 2), std::cos(e.theta) * std::cos(e.phi), 2.0 * kEps);
  }
}

TEST(DcmFromEuler321, MapsBodyAxesToTheirNedDirections) {
  // Heading East, nose 0.2 rad up: b1 points East and up (NED: negative e3).
  const Mat3d alpha = dcm_from_euler321(Euler321<double>{kPi / 2.0, 0.2, 0.0});
  const Vec3d b1_ned = alpha * Vec3d::UnitX();
  EXPECT_LE((b1_ned - Vec3d(0.0, std::cos(0.2), -std::sin(0.2))).norm(), 4.0 * kEps);
  // Rolled right by 0.3 rad, level heading North: b2 (right wing) dips, e3 component > 0.
  const Vec3d b2_ned = dcm_from_euler321(Euler321<double>{0.0, 0.0, 0.3}) * Vec3d::UnitY();
  EXPECT_LE((b2_ned - Vec3d(0.0, std::cos(0.3), std::sin(0.3))).norm(), 4.0 * kEps);
}

TEST(Euler321FromDcm, RecoversTheAnglesInTheirRanges) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 500; ++i) {
    const Euler321<double> e = random_euler(rng);
    const Euler321<double> back = euler321_from_dcm(dcm_from_euler321(e));
    const double tolerance = 8.0 * kEps / std::cos(e.theta);
    EXPECT_NEAR(back.psi, e.psi, tolerance);
    EXPECT_NEAR(back.theta, e.theta, tolerance);
    EXPECT_NEAR(back.phi, e.phi, tolerance);
  }
}

TEST(Euler321FromDcm, RoundTripsAnyRotationIncludingGimbalLock) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < 500; ++i) {
    const double magnitude = angle(rng);
    const Mat3d alpha = test::angle_axis_rotation(magnitude * test::random_unit_vector(rng));
    const Euler321<double> e = euler321_from_dcm(alpha);
    EXPECT_LE(max_abs_difference(dcm_from_euler321(e), alpha), 8.0 * kEps);
    EXPECT_GT(e.psi, -kPi);
    EXPECT_LE(e.psi, kPi);
    EXPECT_GE(e.theta, -kPi / 2.0);
    EXPECT_LE(e.theta, kPi / 2.0);
  }
  for (double theta : {kPi / 2.0, -kPi / 2.0}) {
    for (double offset : {0.0, 1e-12, -1e-12, 1e-8, -1e-8}) {
      const Mat3d alpha = about_e3(0.7) * about_e2(theta + offset) * about_e1(-1.1);
      const Euler321<double> e = euler321_from_dcm(alpha);
      EXPECT_LE(max_abs_difference(dcm_from_euler321(e), alpha), 8.0 * kEps)
          << theta << " " << offset;
    }
  }
}

TEST(Euler321FromDcm, YawOfPiStaysInTheHalfOpenRange) {
  for (double psi : {kPi, -kPi}) {
    const Euler321<double> e = euler321_from_dcm(about_e3(psi));
    EXPECT_NEAR(e.psi, kPi, 2.0 * kEps) << psi;
    EXPECT_GT(e.psi, 0.0) << psi;
  }
  // An exact -0 in alpha_21 with alpha_11 < 0: atan2 alone would answer -pi.
  Mat3d alpha = Mat3d::Identity();
  alpha(0, 0) = -1.0;
  alpha(1, 1) = -1.0;
  alpha(1, 0) = -0.0;
  EXPECT_EQ(euler321_from_dcm(alpha).psi, kPi);
}

TEST(Euler321Rates, MatchTheFiniteDifferenceOfTheAttitude) {
  // eq (3): alpha_dot = alpha omega_body x along the Euler path with the rates M omega_body.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    Euler321<double> e = random_euler(rng);
    e.theta *= 0.8;
    const Vec3d omega_body{rate(rng), rate(rng), rate(rng)};
    const Vec3d euler_rates = euler321_rates_from_body_rates(e.theta, e.phi) * omega_body;
    const Mat3d expected = dcm_from_euler321(e) * test::cross_matrix(omega_body);
    EXPECT_LE(max_abs_difference(dcm_time_derivative(e, euler_rates), expected), 1e-9);
  }
}

TEST(Euler321Rates, BodyRatesMatchTheFiniteDifferenceOfTheAttitude) {
  // omega_body x = alpha^T alpha_dot for any Euler rates.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const Euler321<double> e = random_euler(rng);
    const Vec3d euler_rates{rate(rng), rate(rng), rate(rng)};
    const Mat3d omega_cross =
        dcm_from_euler321(e).transpose() * dcm_time_derivative(e, euler_rates);
    const Vec3d omega_body = body_rates_from_euler321_rates(e.theta, e.phi) * euler_rates;
    EXPECT_LE(max_abs_difference(omega_cross, test::cross_matrix(omega_body)), 1e-9);
  }
}

TEST(Euler321Rates, AreInverses) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 200; ++i) {
    Euler321<double> e = random_euler(rng);
    e.theta *= 0.8;
    const Mat3d product = euler321_rates_from_body_rates(e.theta, e.phi) *
                          body_rates_from_euler321_rates(e.theta, e.phi);
    EXPECT_LE(max_abs_difference(product, Mat3d::Identity()), 1e-14);
  }
}

TEST(Euler321Rates, YawRateOfALevelTurnIsTheTurnRate) {
  // A coordinated level turn banked phi: omega_body = alpha^T omega_T e3 gives psi_dot = omega_T.
  const double turn_rate = 0.3;
  const Euler321<double> e{0.4, 0.05, 0.35};
  const Vec3d omega_body = dcm_from_euler321(e).transpose() * Vec3d(0, 0, turn_rate);
  const Vec3d rates = euler321_rates_from_body_rates(e.theta, e.phi) * omega_body;
  EXPECT_LE((rates - Vec3d(turn_rate, 0, 0)).norm(), 4.0 * kEps);
}

}  // namespace
}  // namespace helix::kinematics
