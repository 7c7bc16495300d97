// Euler 3-2-1 (yaw psi, pitch theta, roll phi) rotation parameters p of the trim (24) and of the
// maneuvers (26e, 26i, 26n, 26o): the attitude alpha = R_{E->B} and the rate matrix S_p.
#pragma once

#include <cmath>

#include "kinematics/angle.hpp"
#include "kinematics/types.hpp"

namespace helix::kinematics {

// Yaw psi about e3, then pitch theta about the new b2, then roll phi about b1 [rad].
template <class T>
struct Euler321 {
  T psi = T(0);
  T theta = T(0);
  T phi = T(0);

  bool operator==(const Euler321&) const = default;
};

// alpha = R(psi e3) R(theta e2) R(phi e1) = R_{E->B}, a_E = alpha a_B; alpha_33 = cos theta cos
// phi as in eq (68).
template <class T>
Mat3<T> dcm_from_euler321(const Euler321<T>& e) {
  using std::cos;
  using std::sin;
  const T c_psi = cos(e.psi);
  const T s_psi = sin(e.psi);
  const T c_theta = cos(e.theta);
  const T s_theta = sin(e.theta);
  const T c_phi = cos(e.phi);
  const T s_phi = sin(e.phi);
  Mat3<T> alpha;
  alpha << c_theta * c_psi, s_phi * s_theta * c_psi - c_phi * s_psi,
      c_phi * s_theta * c_psi + s_phi * s_psi,  //
      c_theta * s_psi, s_phi * s_theta * s_psi + c_phi * c_psi,
      c_phi * s_theta * s_psi - s_phi * c_psi,  //
      -s_theta, s_phi * c_theta, c_phi * c_theta;
  return alpha;
}

// The Euler 3-2-1 angles of alpha = R_{E->B}: psi, phi in (-pi, pi], theta in [-pi/2, pi/2].
// psi = atan2(alpha_21, alpha_11); theta and phi are then read from R(-psi e3) alpha, so that
// near theta = +-pi/2, where psi alone is ill-determined, phi absorbs the error of psi and the
// angles still reproduce alpha (no branch; at exactly theta = +-pi/2 psi = 0 is returned).
template <class T>
Euler321<T> euler321_from_dcm(const Mat3<T>& alpha) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const T psi = atan2(alpha(1, 0), alpha(0, 0));
  const T c_psi = cos(psi);
  const T s_psi = sin(psi);
  const T c_theta = c_psi * alpha(0, 0) + s_psi * alpha(1, 0);
  const T theta = atan2(-alpha(2, 0), c_theta);
  const T phi =
      atan2(s_psi * alpha(0, 2) - c_psi * alpha(1, 2), c_psi * alpha(1, 1) - s_psi * alpha(0, 1));
  return Euler321<T>{wrap_angle(psi), theta, wrap_angle(phi)};
}

// M = S_p^{-1} of eq (26e): (psi_dot, theta_dot, phi_dot) = M omega_body, with omega_body =
// (p, q, r) the body components of the angular velocity (alpha_dot = alpha omega_body x, eq 3).
// Singular at cos theta = 0.
template <class T>
Mat3<T> euler321_rates_from_body_rates(const T& theta, const T& phi) {
  using std::cos;
  using std::sin;
  const T c_phi = cos(phi);
  const T s_phi = sin(phi);
  const T sec_theta = T(1) / cos(theta);
  const T t_theta = sin(theta) * sec_theta;
  Mat3<T> m;
  m << T(0), s_phi * sec_theta, c_phi * sec_theta,  //
      T(0), c_phi, -s_phi,                          //
      T(1), s_phi * t_theta, c_phi * t_theta;
  return m;
}

// S_p of eq (26e), the inverse of euler321_rates_from_body_rates: omega_body = S_p (psi_dot,
// theta_dot, phi_dot).
template <class T>
Mat3<T> body_rates_from_euler321_rates(const T& theta, const T& phi) {
  using std::cos;
  using std::sin;
  const T c_theta = cos(theta);
  const T s_theta = sin(theta);
  const T c_phi = cos(phi);
  const T s_phi = sin(phi);
  Mat3<T> s_p;
  s_p << -s_theta, T(0), T(1),       //
      c_theta * s_phi, c_phi, T(0),  //
      c_theta * c_phi, -s_phi, T(0);
  return s_p;
}

}  // namespace helix::kinematics
