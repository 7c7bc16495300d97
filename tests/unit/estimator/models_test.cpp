// The filter's building blocks against independent references: measurement Jacobians against
// central differences of h through inject(); the strapdown prediction against the closed-form
// trim helix (20c); the double rotation integral against quadrature; the error-state transition
// against the numerical Jacobian of the prediction; the Euler covariance against differences;
// the in-flight alignment against a trim's attitude.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "estimator/alignment.hpp"
#include "estimator/estimator.hpp"
#include "estimator/measurement_models.hpp"
#include "estimator/strapdown.hpp"
#include "estimator_flight.hpp"
#include "kinematics/euler.hpp"
#include "kinematics/trim_helix.hpp"
#include "trim_point.hpp"

namespace helix::estimator {
namespace {

using Dyn = Eigen::VectorXd;

NominalState random_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NominalState x;
  x.r_ned = Vec3{100 * u(rng), 100 * u(rng), -100 + 20 * u(rng)};
  x.v_ned = Vec3{20 + 5 * u(rng), 5 * u(rng), 2 * u(rng)};
  x.attitude = quaternion_from_rotation_vector(Vec3{0.3 * u(rng), 0.2 * u(rng), 3.0 * u(rng)});
  x.gyro_bias_body = 1e-4 * Vec3{u(rng), u(rng), u(rng)};
  x.accel_bias_body = 1e-2 * Vec3{u(rng), u(rng), u(rng)};
  x.wind_ne = Vec2{3 * u(rng), 3 * u(rng)};
  x.baro_bias = u(rng);
  x.heading_bias = 0.01 * u(rng);
  x.gnss_bias_ned = Vec3{u(rng), u(rng), u(rng)};
  return x;
}

// d h(x (+) dx) / d dx at dx = 0 by central differences (h wrapped for angles by `diff`).
Eigen::MatrixXd numeric_jacobian(const std::function<Dyn(const NominalState&)>& h,
                                 const NominalState& x,
                                 const std::function<Dyn(const Dyn&)>& wrap = nullptr) {
  const double eps = 1e-6;
  const int m = static_cast<int>(h(x).size());
  Eigen::MatrixXd j(m, kStates);
  for (int i = 0; i < kStates; ++i) {
    NominalState plus = x, minus = x;
    StateVector d = StateVector::Zero();
    d(i) = eps;
    inject(plus, d);
    inject(minus, -d);
    Dyn diff = h(plus) - h(minus);
    if (wrap) diff = wrap(diff);
    j.col(i) = diff / (2 * eps);
  }
  return j;
}

TEST(MeasurementModels, JacobiansMatchCentralDifferences) {
  std::mt19937_64 rng(7);
  const Vec3 lever(0.8, -0.3, -0.5);
  const Vec3 omega_raw(0.05, -0.1, 0.2);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const NominalState x = random_state(rng);
    const auto check = [&](const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric,
                           const char* what) {
      const double err = (analytic - numeric).cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      EXPECT_LT(err, 2e-8) << what << " trial " << trial << "\nanalytic\n"
                           << analytic << "\nnumeric\n"
                           << numeric;
    };
    check(gnss_position_jacobian(x, lever),
          numeric_jacobian([&](const NominalState& s) { return Dyn(gnss_position(s, lever)); }, x),
          "gnss position");
    check(gnss_velocity_jacobian(x, omega_raw - x.gyro_bias_body, lever),
          numeric_jacobian(
              [&](const NominalState& s) {
                return Dyn(gnss_velocity(s, omega_raw - s.gyro_bias_body, lever));
              },
              x),
          "gnss velocity");
    check(heading_jacobian(x),
          numeric_jacobian(
              [](const NominalState& s) { return Dyn::Constant(1, heading(s)); }, x,
              [](const Dyn& d) { return Dyn::Constant(1, kinematics::wrap_angle(d(0))); }),
          "heading");
    check(airspeed_jacobian(x),
          numeric_jacobian([](const NominalState& s) { return Dyn::Constant(1, airspeed(s)); }, x),
          "airspeed");
    check(baro_altitude_jacobian(),
          numeric_jacobian([](const NominalState& s) { return Dyn::Constant(1, baro_altitude(s)); },
                           x),
          "baro altitude");
  }
  std::printf("[ measured ] largest |analytic - central difference| over 50 states: %.2e\n", worst);
}

TEST(MeasurementModels, HeadingIsTheEulerYawPlusItsBias) {
  NominalState x;
  const kinematics::Euler321<double> e{2.5, 0.2, -0.4};
  x.attitude = Quaternion(kinematics::dcm_from_euler321(e));
  x.heading_bias = 0.01;
  EXPECT_NEAR(heading(x), 2.51, 1e-14);
}

TEST(Strapdown, RotationDoubleIntegralMatchesQuadrature) {
  // T(psi) = int_0^1 (1 - s) R(s psi) ds (Simpson, 4000 intervals).
  for (double scale : {1e-6, 1e-3, 0.3, 0.999, 1.001, 2.0, 4.0}) {
    const Vec3 psi = scale * Vec3(0.6, -0.48, 0.64);
    Mat3 sum = Mat3::Zero();
    const int n = 4000;
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sum += w * (1.0 - s) * kinematics::rotation_tensor(Vec3(s * psi));
    }
    const Mat3 quadrature = sum / (3.0 * n);
    EXPECT_LT((rotation_double_integral(psi) - quadrature).cwiseAbs().maxCoeff(), 1e-13)
        << "|psi| = " << scale;
  }
}

// A trim (constant body rates and specific force) flown by the prediction alone reproduces the
// closed-form helix of eqs (12), (19), (20c).
TEST(Strapdown, PredictionIsExactOnATrimHelix) {
  kinematics::TrimHelix<double> helix;
  helix.alpha_0 = kinematics::dcm_from_euler321(kinematics::Euler321<double>{0.3, 0.05, 0.2});
  helix.v_body = Vec3(20.0, 1.0, 0.5);
  helix.turn_rate = 0.1;
  helix.r_ned_0 = Vec3(10.0, -20.0, -100.0);
  const Vec3 g(0.0, 0.0, 9.80665);
  const Vec3 omega = helix.omega_body();
  const Vec3 a0 = Vec3(0, 0, helix.turn_rate).cross(helix.velocity_ned_at(0.0));
  const Vec3 f = helix.alpha_0.transpose() * (a0 - g);
  NominalState x;
  x.r_ned = helix.r_ned_0;
  x.v_ned = helix.velocity_ned_at(0.0);
  x.attitude = Quaternion(helix.alpha_0);
  const double dt = 0.02;
  double worst_r = 0.0, worst_v = 0.0, worst_a = 0.0;
  for (int k = 1; k <= 3000; ++k) {
    predict_nominal(x, ImuInterval{omega, f, dt}, g, 1.0);
    const double t = k * dt;
    worst_r = std::max(worst_r, (x.r_ned - helix.position_ned_at(t)).norm());
    worst_v = std::max(worst_v, (x.v_ned - helix.velocity_ned_at(t)).norm());
    worst_a = std::max(worst_a, (x.alpha() - helix.attitude_at(t)).cwiseAbs().maxCoeff());
  }
  std::printf(
      "[ measured ] 60 s of a 0.1 rad/s trim helix: position %.2e m, velocity %.2e m/s, "
      "attitude %.2e\n",
      worst_r, worst_v, worst_a);
  EXPECT_LT(worst_r, 1e-9);
  EXPECT_LT(worst_v, 1e-11);
  EXPECT_LT(worst_a, 1e-12);
}

Covariance dense_transition(const Transition& t) {
  Covariance phi = Covariance::Identity();
  phi.block<3, 3>(kPosition, kVelocity) = t.r_v * Mat3::Identity();
  phi.block<3, 3>(kPosition, kAttitude) = t.r_theta;
  phi.block<3, 3>(kPosition, kAccelBias) = t.r_ba;
  phi.block<3, 3>(kPosition, kGyroBias) = t.r_bg;
  phi.block<3, 3>(kVelocity, kAttitude) = t.v_theta;
  phi.block<3, 3>(kVelocity, kGyroBias) = t.v_bg;
  phi.block<3, 3>(kVelocity, kAccelBias) = t.v_ba;
  phi.block<3, 3>(kAttitude, kGyroBias) = t.theta_bg;
  phi(kWind, kWind) = phi(kWind + 1, kWind + 1) = 1.0 + t.wind;
  return phi;
}

// Phi against the numerical Jacobian of the prediction (x (+) dx, same raw samples) (-) x.
TEST(Strapdown, TransitionMatchesTheNumericalJacobianOfThePrediction) {
  std::mt19937_64 rng(3);
  const Vec3 g(0.0, 0.0, 9.80665);
  for (int trial = 0; trial < 10; ++trial) {
    const NominalState x0 = random_state(rng);
    const Vec3 omega0(0.1, -0.2, 0.3), omega1(0.12, -0.18, 0.31);
    const Vec3 f0(1.0, 0.5, -9.5), f1(1.1, 0.45, -9.6);
    const double dt = 0.02, decay = std::exp(-dt / 10.0);
    const auto propagate = [&](NominalState x) {
      predict_nominal(x, interval(omega0, f0, omega1, f1, dt, x), g, decay);
      return x;
    };
    const NominalState x1 = propagate(x0);
    Eigen::Matrix<double, kStates, kStates> numeric;
    const double eps = 1e-6;
    for (int i = 0; i < kStates; ++i) {
      NominalState plus = x0, minus = x0;
      StateVector d = StateVector::Zero();
      d(i) = eps;
      inject(plus, d);
      inject(minus, -d);
      numeric.col(i) =
          (difference(propagate(plus), x1) - difference(propagate(minus), x1)) / (2 * eps);
    }
    NominalState x = x0;
    const Transition t = predict_nominal(x, interval(omega0, f0, omega1, f1, dt, x), g, decay);
    const Covariance phi = dense_transition(t);
    // Exact to the differences' own error (~1e-8), but velocity <- gyro bias, kept to leading
    // order in dt: relative error O(|omega| dt) ~ 1 %.
    for (const Block& row : kBlocks) {
      for (const Block& col : kBlocks) {
        const auto exact = numeric.block(row.offset, col.offset, row.size, col.size);
        const double err =
            (phi.block(row.offset, col.offset, row.size, col.size) - exact).cwiseAbs().maxCoeff();
        const bool leading_order = row.offset == kVelocity && col.offset == kGyroBias;
        const double bound = leading_order ? 1e-2 * exact.cwiseAbs().maxCoeff() : 1e-7;
        EXPECT_LT(err, bound) << row.name << " <- " << col.name << ", trial " << trial;
      }
    }
  }
}

TEST(Strapdown, SparseCovariancePropagationEqualsTheDenseProduct) {
  std::mt19937_64 rng(5);
  const NominalState x = random_state(rng);
  const ImuInterval u{Vec3(0.1, -0.2, 0.3), Vec3(1.0, 0.5, -9.5), 0.02};
  NominalState moved = x;
  const Transition t = predict_nominal(moved, u, Vec3(0, 0, 9.81), 0.99);
  const Covariance phi = dense_transition(t);
  Eigen::Matrix<double, kStates, kStates> a = Eigen::Matrix<double, kStates, kStates>::Random();
  Covariance p = a * a.transpose();
  const Covariance dense = phi * p * phi.transpose();
  propagate_covariance(p, t);
  EXPECT_LT((p - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff());
}

TEST(EulerCovariance, IsTheRotationVectorCovarianceMappedToEulerAngles) {
  std::mt19937_64 rng(11);
  const NominalState x = random_state(rng);
  Eigen::Matrix<double, kStates, kStates> a = Eigen::Matrix<double, kStates, kStates>::Random();
  const Covariance p = a * a.transpose();
  // J = d (phi, theta, psi) / d dtheta by central differences.
  Mat3 j;
  for (int i = 0; i < 3; ++i) {
    NominalState plus = x, minus = x;
    StateVector d = StateVector::Zero();
    d(kAttitude + i) = 1e-6;
    inject(plus, d);
    inject(minus, -d);
    const auto ep = kinematics::euler321_from_dcm(plus.alpha());
    const auto em = kinematics::euler321_from_dcm(minus.alpha());
    j.col(i) = Vec3(kinematics::wrap_angle(ep.phi - em.phi), ep.theta - em.theta,
                    kinematics::wrap_angle(ep.psi - em.psi)) /
               2e-6;
  }
  const Covariance pe = euler_covariance(p, x.attitude);
  EXPECT_LT((pe.block<3, 3>(kAttitude, kAttitude) -
             j * p.block<3, 3>(kAttitude, kAttitude) * j.transpose())
                .cwiseAbs()
                .maxCoeff(),
            1e-7);
  EXPECT_LT((pe.block<3, 3>(kAttitude, kPosition) - j * p.block<3, 3>(kAttitude, kPosition))
                .cwiseAbs()
                .maxCoeff(),
            1e-7);
  EXPECT_TRUE((pe.block<3, 3>(kPosition, kVelocity) == p.block<3, 3>(kPosition, kVelocity)));
}

// The alignment recovers a trim's attitude from its specific force, body rates and velocity.
TEST(Alignment, RecoversTheAttitudeOfATurnTrim) {
  const helix::test::TrimPoint trim =
      helix::test::trim_point(test::lynx(), vehicle::FlightCondition{20.0, 1.0, 0.15, 100.0, 0.0});
  ASSERT_TRUE(trim.ok());
  const vehicle::State<double>& s = trim.state;
  const Mat3 alpha = s.alpha();
  const Vec3 f = trim.outputs.force_aero_body / test::lynx().mass;
  const Alignment a = align_in_trim(s.omega_body, f, alpha * s.v_body, s.attitude.psi, 0.0,
                                    Vec3(0, 0, vehicle::kStandardGravity));
  ASSERT_TRUE(a.ok()) << a.reason.data();
  const double angle =
      rotation_vector_from_quaternion(a.attitude * Quaternion(alpha).conjugate()).norm();
  std::printf(
      "[ measured ] alignment in a climbing turn trim (bank %.1f deg): %.2e rad in %d "
      "iterations\n",
      s.attitude.phi * 180 / M_PI, angle, a.iterations);
  EXPECT_LT(angle, 1e-9);
}

TEST(Alignment, LevelsOnGravityAndRefusesFreeFall) {
  const Mat3 alpha = kinematics::dcm_from_euler321(kinematics::Euler321<double>{-1.0, 0.3, -0.5});
  const Vec3 g(0, 0, 9.81);
  const Alignment a =
      align_in_trim(Vec3::Zero(), Vec3(alpha.transpose() * -g), Vec3::Zero(), -1.0, 0.0, g);
  ASSERT_TRUE(a.ok());
  EXPECT_LT((a.attitude.toRotationMatrix() - alpha).cwiseAbs().maxCoeff(), 1e-14);
  const Alignment fall = align_in_trim(Vec3::Zero(), Vec3(0.1, 0, 0), Vec3::Zero(), 0.0, 0.0, g);
  EXPECT_FALSE(fall.ok());
  EXPECT_NE(std::string(fall.reason.data()).find("too small to level"), std::string::npos);
}

}  // namespace
}  // namespace helix::estimator
