// Strapdown inertial navigation on a flat, non-rotating Earth (the contract's NED frame): the
// nominal-state prediction over one IMU interval and the error-state transition matrix.
//
// Over [t0, t0 + dt] the bias-corrected angular rate w and specific force f are taken constant
// in body axes (the mean of the samples at both ends), so the prediction is exact for a trim
// (eqs 10-20: constant body rates and loads) and second order otherwise:
//   alpha1 = alpha0 R(w dt)                                   (eq 13)
//   v1 = v0 + alpha0 S(w dt) f dt + g dt                      (eqs 21-22: S, the mean rotation)
//   r1 = r0 + v0 dt + alpha0 T(w dt) f dt^2 + g dt^2 / 2,     T(psi) = sum_k (psi x)^k / (k + 2)!
#pragma once

#include <cmath>

#include "estimator/error_state.hpp"
#include "kinematics/rotation.hpp"

namespace helix::estimator {

namespace detail {
// (phi^2/2 - 1 + cos phi) / phi^4 = sum_k (-phi^2)^k / (2k + 4)!: series below phi^2 = 1 (first
// omitted term 1/20! ~ 4e-19), closed form above (relative cancellation below 1e-15 there).
inline constexpr auto kCosRemainderSeries =
    kinematics::detail::alternating_inverse_factorials<8>(4);
inline double cos_remainder_over_phi4(double phi_sq) {
  if (phi_sq < 1.0) {
    return kinematics::detail::polynomial(phi_sq, kCosRemainderSeries);
  }
  return (0.5 * phi_sq - 1.0 + std::cos(std::sqrt(phi_sq))) / (phi_sq * phi_sq);
}
}  // namespace detail

// T(psi) = (1/dt^2) int_0^dt int_0^tau R(s psi / dt) ds dtau = 1/2 I + ((phi - sin phi)/phi^3)
// psi x + ((phi^2/2 - 1 + cos phi)/phi^4) psi x psi x: the double integral of the rotation.
inline Mat3 rotation_double_integral(const Vec3& psi) {
  const double phi_sq = psi.squaredNorm();
  const double c1 = kinematics::phi_minus_sin_phi_over_phi_cubed(phi_sq);
  const double c2 = detail::cos_remainder_over_phi4(phi_sq);
  const Mat3 k = kinematics::skew(psi);
  Mat3 t = c1 * k + c2 * (k * k);
  t.diagonal().array() += 0.5;
  return t;
}

// Bias-corrected inertial inputs held over one interval.
struct ImuInterval {
  Vec3 omega_body = Vec3::Zero();           // rad/s
  Vec3 specific_force_body = Vec3::Zero();  // m/s^2
  double dt = 0.0;                          // s
};

// Mean of two consecutive raw samples minus the estimated biases.
inline ImuInterval interval(const Vec3& omega0, const Vec3& f0, const Vec3& omega1, const Vec3& f1,
                            double dt, const NominalState& x) {
  return ImuInterval{0.5 * (omega0 + omega1) - x.gyro_bias_body,
                     0.5 * (f0 + f1) - x.accel_bias_body, dt};
}

// The non-zero blocks of the error-state transition Phi = I + A over one interval, with
// dv_f = alpha0 S(w dt) f dt and dr_f = alpha0 T(w dt) f dt^2 the specific-force increments:
//   r <- v: dt I,  r <- theta: -[dr_f]x,  r <- b_a: -alpha0 T dt^2,  r <- b_g: [alpha0 f]x alpha0
//   dt^3/6 v <- theta: -[dv_f]x,  v <- b_a: -alpha0 S dt,  v <- b_g: [alpha0 f]x alpha0 dt^2 / 2
//   theta <- b_g: -alpha0 S dt,  wind <- wind: e^(-dt/tau) - 1
// exact to first order in the error except the b_g couplings of r and v (leading order in dt).
struct Transition {
  double r_v = 0.0;
  Mat3 r_theta, r_ba, r_bg;
  Mat3 v_theta, v_bg, v_ba;
  Mat3 theta_bg;
  double wind = 0.0;
};

// Predicts the nominal state over the interval (header; the biases constant, the wind decayed
// by `wind_decay`) and returns the transition of its error.
inline Transition predict_nominal(NominalState& x, const ImuInterval& u, const Vec3& gravity_ned,
                                  double wind_decay) {
  const double dt = u.dt;
  const Vec3 psi = u.omega_body * dt;
  const Mat3 alpha0 = x.alpha();
  const Mat3 s = kinematics::rotation_integral(psi);
  const Mat3 t2 = rotation_double_integral(psi);
  const Vec3 dv = alpha0 * (s * u.specific_force_body) * dt;
  const Vec3 dr = alpha0 * (t2 * u.specific_force_body) * (dt * dt);
  const Mat3 f_cross_alpha = kinematics::skew(Vec3(alpha0 * u.specific_force_body)) * alpha0;
  Transition t;
  t.r_v = dt;
  t.r_theta = -kinematics::skew(dr);
  t.r_ba = -alpha0 * t2 * (dt * dt);
  t.r_bg = f_cross_alpha * (dt * dt * dt / 6.0);
  t.v_theta = -kinematics::skew(dv);
  t.v_ba = -alpha0 * s * dt;
  t.v_bg = f_cross_alpha * (0.5 * dt * dt);
  t.theta_bg = -alpha0 * s * dt;
  t.wind = wind_decay - 1.0;
  x.r_ned += x.v_ned * dt + dr + 0.5 * gravity_ned * (dt * dt);
  x.v_ned += dv + gravity_ned * dt;
  x.attitude = (x.attitude * quaternion_from_rotation_vector(psi)).normalized();
  x.wind_ne *= wind_decay;
  return t;
}

// P <- Phi P Phi^T for Phi = I + A with the sparse A of `t`: the rows, then the columns of the
// blocks that A touches (about 5000 flops instead of 2 n^3 = 21000).
inline void propagate_covariance(Covariance& p, const Transition& t) {
  using Rows3 = Eigen::Matrix<double, 3, kStates>;
  // M = Phi P: rows of position, velocity, attitude and wind change.
  const Rows3 pv = p.middleRows<3>(kVelocity);
  const Rows3 pth = p.middleRows<3>(kAttitude);
  const Rows3 pbg = p.middleRows<3>(kGyroBias);
  const Rows3 pba = p.middleRows<3>(kAccelBias);
  p.middleRows<3>(kPosition) += t.r_v * pv + t.r_theta * pth + t.r_bg * pbg + t.r_ba * pba;
  p.middleRows<3>(kVelocity) += t.v_theta * pth + t.v_bg * pbg + t.v_ba * pba;
  p.middleRows<3>(kAttitude) += t.theta_bg * pbg;
  p.middleRows<2>(kWind) *= 1.0 + t.wind;
  // Phi P Phi^T = M Phi^T: the same on the columns.
  using Cols3 = Eigen::Matrix<double, kStates, 3>;
  const Cols3 mv = p.middleCols<3>(kVelocity);
  const Cols3 mth = p.middleCols<3>(kAttitude);
  const Cols3 mbg = p.middleCols<3>(kGyroBias);
  const Cols3 mba = p.middleCols<3>(kAccelBias);
  p.middleCols<3>(kPosition) += t.r_v * mv + mth * t.r_theta.transpose() +
                                mbg * t.r_bg.transpose() + mba * t.r_ba.transpose();
  p.middleCols<3>(kVelocity) +=
      mth * t.v_theta.transpose() + mbg * t.v_bg.transpose() + mba * t.v_ba.transpose();
  p.middleCols<3>(kAttitude) += mbg * t.theta_bg.transpose();
  p.middleCols<2>(kWind) *= 1.0 + t.wind;
}

}  // namespace helix::estimator
