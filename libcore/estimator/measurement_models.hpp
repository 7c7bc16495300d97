// Measurement models h(x) of each sensor of the vehicle contract and their Jacobians with respect
// to the error state (docs/estimator.md gives the derivations; tests check them against central
// differences of h through inject()):
//   GNSS position  z = r + alpha l + b_gnss                H: I (r), -[alpha l]x (theta), I
//   (b_gnss) GNSS velocity  z = v + alpha (w x l)                   H: I (v), -[alpha (w x l)]x
//   (theta), alpha [l]x (b_g) heading        z = atan2(alpha_21, alpha_11) + b_psi   H: (-c1x c1z,
//   -c1y c1z, c1x^2 + c1y^2) / (c1x^2 + c1y^2), 1 airspeed       z = |v - (w_n, w_e, 0)| H: u^T /
//   |u| (v), -(u_n, u_e) / |u| (wind) baro altitude  z = -r_d + b_baro                       H: -1
//   (r_d), 1 (b_baro)
// with l the antenna lever arm (body), w the bias-corrected body rate, c1 = alpha e1.
#pragma once

#include <cmath>

#include "estimator/error_state.hpp"

namespace helix::estimator {

using Jacobian3 = Eigen::Matrix<double, 3, kStates>;

inline Vec3 gnss_position(const NominalState& x, const Vec3& antenna_body) {
  return x.r_ned + x.alpha() * antenna_body + x.gnss_bias_ned;
}

inline Jacobian3 gnss_position_jacobian(const NominalState& x, const Vec3& antenna_body) {
  Jacobian3 h = Jacobian3::Zero();
  h.block<3, 3>(0, kPosition).setIdentity();
  h.block<3, 3>(0, kAttitude) = -kinematics::skew(Vec3(x.alpha() * antenna_body));
  h.block<3, 3>(0, kGnssBias).setIdentity();
  return h;
}

inline Vec3 gnss_velocity(const NominalState& x, const Vec3& omega_body, const Vec3& antenna_body) {
  return x.v_ned + x.alpha() * omega_body.cross(antenna_body);
}

// `omega_body` is the bias-corrected rate (raw - x.gyro_bias_body).
inline Jacobian3 gnss_velocity_jacobian(const NominalState& x, const Vec3& omega_body,
                                        const Vec3& antenna_body) {
  const Mat3 alpha = x.alpha();
  Jacobian3 h = Jacobian3::Zero();
  h.block<3, 3>(0, kVelocity).setIdentity();
  h.block<3, 3>(0, kAttitude) = -kinematics::skew(Vec3(alpha * omega_body.cross(antenna_body)));
  h.block<3, 3>(0, kGyroBias) = alpha * kinematics::skew(antenna_body);
  return h;
}

inline double heading(const NominalState& x) {
  const Mat3 alpha = x.alpha();
  return kinematics::wrap_angle(std::atan2(alpha(1, 0), alpha(0, 0)) + x.heading_bias);
}

inline Row heading_jacobian(const NominalState& x) {
  const Vec3 c1 = x.alpha().col(0);
  const double horizontal_sq = c1.x() * c1.x() + c1.y() * c1.y();
  Row h = Row::Zero();
  h(kAttitude + 0) = -c1.x() * c1.z() / horizontal_sq;
  h(kAttitude + 1) = -c1.y() * c1.z() / horizontal_sq;
  h(kAttitude + 2) = 1.0;
  h(kHeadingBias) = 1.0;
  return h;
}

inline Vec3 air_velocity_ned(const NominalState& x) {
  return x.v_ned - Vec3(x.wind_ne.x(), x.wind_ne.y(), 0.0);
}

inline double airspeed(const NominalState& x) { return air_velocity_ned(x).norm(); }

inline Row airspeed_jacobian(const NominalState& x) {
  const Vec3 u = air_velocity_ned(x);
  const double speed = u.norm();
  Row h = Row::Zero();
  h.segment<3>(kVelocity) = u.transpose() / speed;
  h(kWind + 0) = -u.x() / speed;
  h(kWind + 1) = -u.y() / speed;
  return h;
}

inline double baro_altitude(const NominalState& x) { return -x.r_ned.z() + x.baro_bias; }

inline Row baro_altitude_jacobian() {
  Row h = Row::Zero();
  h(kPosition + 2) = -1.0;
  h(kBaroBias) = 1.0;
  return h;
}

}  // namespace helix::estimator
