// The tracked outputs of section IV-B, y = (|v|, v_y, V_z, p, q, Omega, phi, theta): speed, body
// lateral velocity, climb rate (positive UP), roll and pitch rates, turn rate Omega = (alpha
// omega).e3, roll and pitch angles — all invariant under horizontal translation and rotation
// about e3, so one gain serves a trim wherever and whichever way it is flown.
//
// The speed enters as the velocity along a reference direction d (the goal's velocity direction
// in body axes, b1 at hover): d.v equals |v| on the goal and has the same first-order variation,
// and stays differentiable at hover, where |v| is not.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "kinematics/euler.hpp"
#include "kinematics/types.hpp"

namespace helix::control {

inline constexpr int kOutputs = 8;
inline constexpr std::array<const char*, kOutputs> kOutputNames = {
    "speed", "v_body_y", "climb_rate", "p", "q", "turn_rate", "phi", "theta"};
using OutputVector = Eigen::Matrix<double, kOutputs, 1>;

// Below this speed [m/s] the reference direction is b1 (forward) instead of v/|v|.
inline constexpr double kHoverSpeed = 0.5;

// d for a body-frame velocity: v/|v|, or b1 below kHoverSpeed.
inline kinematics::Vec3<double> speed_direction(const kinematics::Vec3<double>& v_body) {
  const double s = v_body.norm();
  return s > kHoverSpeed ? kinematics::Vec3<double>(v_body / s) : kinematics::Vec3<double>::UnitX();
}

// y for inertial velocity v_body and rates omega_body at `attitude`, speed along d.
template <class T>
Eigen::Matrix<T, kOutputs, 1> tracking_outputs(const kinematics::Vec3<T>& v_body,
                                               const kinematics::Vec3<T>& omega_body,
                                               const kinematics::Euler321<T>& attitude,
                                               const kinematics::Vec3<double>& d) {
  const kinematics::Mat3<T> alpha = kinematics::dcm_from_euler321(attitude);
  Eigen::Matrix<T, kOutputs, 1> y;
  y(0) = d.cast<T>().dot(v_body);
  y(1) = v_body.y();
  y(2) = -(alpha.row(2) * v_body)(0);
  y(3) = omega_body.x();
  y(4) = omega_body.y();
  y(5) = (alpha.row(2) * omega_body)(0);
  y(6) = attitude.phi;
  y(7) = attitude.theta;
  return y;
}

}  // namespace helix::control
