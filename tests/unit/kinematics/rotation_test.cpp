// Tests of R(psi), eq (13), and S(psi), eqs (21)-(22), against AngleAxis, the exponential
// series and quadrature.
#include "kinematics/rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "kinematics/angle.hpp"
#include "reference.hpp"

namespace helix::kinematics {
namespace {

using test::angle_axis_rotation;
using test::kEps;
using test::Mat3d;
using test::max_abs_difference;
using test::Vec3d;

// Rotation vectors with directions uniform on the sphere and angles from 1e-12 to 3 pi: half
// log-uniform, half uniform, plus the whole turns pi, 2 pi and 3 pi.
std::vector<Vec3d> sample_rotation_vectors() {
  std::mt19937_64 rng(20070101);
  std::uniform_real_distribution<double> log_angle(std::log(1e-12), std::log(3.0 * kPi));
  std::uniform_real_distribution<double> angle(0.0, 3.0 * kPi);
  std::vector<Vec3d> psis;
  for (int i = 0; i < 1000; ++i) {
    const double small = std::exp(log_angle(rng));
    psis.push_back(small * test::random_unit_vector(rng));
    const double large = angle(rng);
    psis.push_back(large * test::random_unit_vector(rng));
  }
  for (double turns : {1.0, 2.0, 3.0}) {
    psis.push_back(turns * kPi * test::random_unit_vector(rng));
  }
  return psis;
}

long double sin_phi_over_phi_reference(long double x) {
  if (x == 0.0L) {
    return 1.0L;
  }
  const long double phi = std::sqrt(x);
  return std::sin(phi) / phi;
}

long double one_minus_cos_phi_over_phi_sq_reference(long double x) {
  if (x == 0.0L) {
    return 0.5L;
  }
  const long double half_phi = 0.5L * std::sqrt(x);
  const long double s = std::sin(half_phi) / half_phi;
  return 0.5L * s * s;
}

// sum (-x)^k/(2k+3)! to convergence below x = 16, the closed form above (where, in long double,
// its cancellation costs less than 1e-19).
long double phi_minus_sin_phi_over_phi_cubed_reference(long double x) {
  if (x < 16.0L) {
    long double term = 1.0L / 6.0L;
    long double sum = term;
    for (int k = 1; k < 60; ++k) {
      term *= -x / ((2.0L * k + 2.0L) * (2.0L * k + 3.0L));
      sum += term;
    }
    return sum;
  }
  const long double phi = std::sqrt(x);
  return (phi - std::sin(phi)) / (phi * x);
}

// Sample phi^2 on a log grid from 1e-30 to x_max and densely around both series switches.
std::vector<double> sample_phi_sq(double x_max) {
  std::vector<double> xs{0.0};
  for (int k = -30000; std::pow(10.0, 1e-3 * k) <= x_max; ++k) {
    xs.push_back(std::pow(10.0, 1e-3 * k));
  }
  for (double x_switch : {1e-2, 9.0}) {
    if (x_switch > x_max) {
      continue;
    }
    for (int j = -5000; j <= 5000; ++j) {
      xs.push_back(x_switch * (1.0 + 1e-6 * j));
    }
    xs.push_back(std::nextafter(x_switch, 0.0));
    xs.push_back(x_switch);
  }
  return xs;
}

double relative_error(double value, long double reference) {
  return static_cast<double>(std::abs((value - reference) / reference));
}

TEST(Skew, ActsAsTheCrossProduct) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int i = 0; i < 100; ++i) {
    const Vec3d a{u(rng), u(rng), u(rng)};
    const Vec3d b{u(rng), u(rng), u(rng)};
    EXPECT_LE(max_abs_difference(skew(a) * b, a.cross(b)), 1e-13);
    EXPECT_EQ(skew(a) + skew(a).transpose(), Mat3d::Zero());
  }
}

// Both branches of each coefficient, and the switch between them, to ~1e-16 relative. The
// ranges of sin(phi)/phi (phi <= 2) and (1 - cos phi)/phi^2 (phi <= 3) stay clear of their
// zeros at pi and 2 pi, near which the relative error of an evaluation through phi = sqrt(x)
// blows up.
TEST(RotationCoefficients, AccurateOnBothSidesOfTheSeriesSwitch) {
  double worst_sin = 0.0;
  for (double x : sample_phi_sq(4.0)) {
    worst_sin =
        std::max(worst_sin, relative_error(sin_phi_over_phi(x), sin_phi_over_phi_reference(x)));
  }
  double worst_cos = 0.0;
  for (double x : sample_phi_sq(9.0)) {
    worst_cos = std::max(worst_cos, relative_error(one_minus_cos_phi_over_phi_sq(x),
                                                   one_minus_cos_phi_over_phi_sq_reference(x)));
  }
  double worst_sin3 = 0.0;
  for (double x : sample_phi_sq(1e4)) {
    worst_sin3 =
        std::max(worst_sin3, relative_error(phi_minus_sin_phi_over_phi_cubed(x),
                                            phi_minus_sin_phi_over_phi_cubed_reference(x)));
  }
  EXPECT_LE(worst_sin, 2.5 * kEps);
  EXPECT_LE(worst_cos, 2.5 * kEps);
  EXPECT_LE(worst_sin3, 2.5 * kEps);
}

TEST(RotationTensor, OrthonormalWithUnitDeterminantAndFixesItsAxis) {
  for (const Vec3d& psi : sample_rotation_vectors()) {
    const Mat3d r = rotation_tensor(psi);
    EXPECT_LE(max_abs_difference(r.transpose() * r, Mat3d::Identity()), 8.0 * kEps) << psi;
    EXPECT_NEAR(r.determinant(), 1.0, 8.0 * kEps) << psi;
    EXPECT_LE((r * psi - psi).norm(), 8.0 * kEps * psi.norm()) << psi;
  }
}

// A few ulp, growing with phi: phi = |psi| itself is rounded by ~eps phi.
double tolerance(const Vec3d& psi) { return 8.0 * kEps * std::max(1.0, psi.norm()); }

TEST(RotationTensor, EqualsAngleAxis) {
  for (const Vec3d& psi : sample_rotation_vectors()) {
    EXPECT_LE(max_abs_difference(rotation_tensor(psi), angle_axis_rotation(psi)), tolerance(psi))
        << psi;
  }
}

TEST(RotationTensor, EqualsTheExponentialSeries) {
  for (const Vec3d& psi : sample_rotation_vectors()) {
    EXPECT_LE(max_abs_difference(rotation_tensor(psi), test::exponential_series(psi)),
              tolerance(psi))
        << psi;
  }
}

TEST(RotationTensor, IdentityAtZeroAndSecondOrderAtTinyAngles) {
  EXPECT_EQ(rotation_tensor(Vec3d::Zero().eval()), Mat3d::Identity());
  std::mt19937_64 rng(11);
  for (double phi : {1e-12, 1e-8, 1e-4}) {
    const Vec3d psi = phi * test::random_unit_vector(rng);
    const Mat3d r = rotation_tensor(psi);
    ASSERT_TRUE(r.allFinite()) << phi;
    // exp(psi x) to third order; the omitted phi^4/24 <= 4.2e-18.
    const Mat3d k = test::cross_matrix(psi);
    const Mat3d expansion = Mat3d::Identity() + k + k * k / 2.0 + k * k * k / 6.0;
    EXPECT_LE(max_abs_difference(r, expansion), 2.0 * kEps) << phi;
  }
}

TEST(RotationTensor, IsTheIdentityPlusSkewTimesRotationIntegral) {
  // R(psi) - I = psi x S(psi): term by term, sum (psi x)^(k+1)/(k+1)! of eqs (13), (21).
  for (const Vec3d& psi : sample_rotation_vectors()) {
    const Mat3d lhs = rotation_tensor(psi) - Mat3d::Identity();
    const Mat3d rhs = test::cross_matrix(psi) * rotation_integral(psi);
    EXPECT_LE(max_abs_difference(lhs, rhs), 16.0 * kEps * std::max(1.0, psi.norm())) << psi;
  }
}

TEST(RotationIntegral, EqualsTheMeanRotationByQuadrature) {
  std::mt19937_64 rng(22);
  // phi = |a| t on both sides of the series switch at phi = 3 and up to several turns.
  for (double phi : {1e-6, 0.1, 1.0, 2.999, 3.001, 3.0 * kPi, 20.0}) {
    for (double t : {0.5, 2.0, 20.0}) {
      const Vec3d a = (phi / t) * test::random_unit_vector(rng);
      const Vec3d psi = t * a;
      const Mat3d quadrature = test::mean_rotation_by_quadrature(a, t, 2000);
      EXPECT_LE(max_abs_difference(rotation_integral(psi), quadrature), 1e-14)
          << "phi = " << phi << ", t = " << t;
    }
  }
}

TEST(RotationIntegral, EqualsItsSeries) {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> angle(0.0, 5.0);
  for (int i = 0; i < 500; ++i) {
    const double magnitude = angle(rng);
    const Vec3d psi = magnitude * test::random_unit_vector(rng);
    EXPECT_LE(max_abs_difference(rotation_integral(psi), test::rotation_integral_series(psi)),
              8.0 * kEps)
        << psi;
  }
}

TEST(RotationIntegral, IdentityAtZeroAndSecondOrderAtTinyAngles) {
  EXPECT_EQ(rotation_integral(Vec3d::Zero().eval()), Mat3d::Identity());
  std::mt19937_64 rng(44);
  for (double phi : {1e-12, 1e-8, 1e-4}) {
    const Vec3d psi = phi * test::random_unit_vector(rng);
    const Mat3d s = rotation_integral(psi);
    ASSERT_TRUE(s.allFinite()) << phi;
    const Mat3d k = test::cross_matrix(psi);
    const Mat3d expansion = Mat3d::Identity() + k / 2.0 + k * k / 6.0 + k * k * k / 24.0;
    EXPECT_LE(max_abs_difference(s, expansion), 2.0 * kEps) << phi;
  }
}

TEST(RotationAboutDown, TurnsNorthTowardsEastForPositiveAngles) {
  const Vec3d north = rotation_about_down(kPi / 2.0) * Vec3d::UnitX();
  EXPECT_LE((north - Vec3d::UnitY()).norm(), kEps);
  for (double angle : {-7.0, -kPi, -1.0, 0.0, 1e-9, 0.3, 2.0, kPi, 9.0}) {
    const Mat3d reference = Eigen::AngleAxisd(angle, Vec3d::UnitZ()).toRotationMatrix();
    EXPECT_LE(max_abs_difference(rotation_about_down(angle), reference), 2.0 * kEps) << angle;
    EXPECT_LE(max_abs_difference(rotation_about_down(angle), rotation_tensor(Vec3d(0, 0, angle))),
              4.0 * kEps)
        << angle;
  }
}

TEST(RotationIntegralAboutDown, EqualsTheMeanRotationByQuadrature) {
  for (double angle : {-20.0, -3.001, -1.0, -1e-7, 0.0, 1e-7, 0.05, 0.1001, 2.999, 3.001, 9.0}) {
    const Mat3d quadrature = angle == 0.0
                                 ? Mat3d::Identity()
                                 : test::mean_rotation_by_quadrature(Vec3d(0, 0, angle), 1.0, 2000);
    EXPECT_LE(max_abs_difference(rotation_integral_about_down(angle), quadrature), 1e-14) << angle;
    EXPECT_LE(max_abs_difference(rotation_integral_about_down(angle),
                                 rotation_integral(Vec3d(0, 0, angle))),
              4.0 * kEps)
        << angle;
  }
}

}  // namespace
}  // namespace helix::kinematics
