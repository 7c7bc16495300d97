// The one packing of the vehicle state x = (v_body, omega_body, phi, theta, psi, r_ned) into 12
// scalars, shared by the maneuver transcription (26b-26e) and the simulator's integrator.
#pragma once

#include "vehicle/model.hpp"

namespace helix::vehicle {

inline constexpr int kStateSize = 12;

// Offsets of each member in the packed vector.
namespace state_index {
inline constexpr int kV = 0;
inline constexpr int kOmega = 3;
inline constexpr int kPhi = 6;
inline constexpr int kTheta = 7;
inline constexpr int kPsi = 8;
inline constexpr int kR = 9;
}  // namespace state_index

template <class T>
State<T> unpack_state(const T* x) {
  namespace ix = state_index;
  State<T> s;
  s.v_body = kinematics::Vec3<T>(x[ix::kV], x[ix::kV + 1], x[ix::kV + 2]);
  s.omega_body = kinematics::Vec3<T>(x[ix::kOmega], x[ix::kOmega + 1], x[ix::kOmega + 2]);
  s.attitude = kinematics::Euler321<T>{x[ix::kPsi], x[ix::kTheta], x[ix::kPhi]};
  s.r_ned = kinematics::Vec3<T>(x[ix::kR], x[ix::kR + 1], x[ix::kR + 2]);
  return s;
}

// Writes the 12 scalars of a state (or, with the same layout, of its derivative).
template <class T>
void pack_state(const kinematics::Vec3<T>& v_body, const kinematics::Vec3<T>& omega_body,
                const kinematics::Euler321<T>& attitude, const kinematics::Vec3<T>& r_ned, T* x) {
  namespace ix = state_index;
  for (int i = 0; i < 3; ++i) {
    x[ix::kV + i] = v_body(i);
    x[ix::kOmega + i] = omega_body(i);
    x[ix::kR + i] = r_ned(i);
  }
  x[ix::kPhi] = attitude.phi;
  x[ix::kTheta] = attitude.theta;
  x[ix::kPsi] = attitude.psi;
}

template <class T>
void pack_state(const State<T>& s, T* x) {
  pack_state(s.v_body, s.omega_body, s.attitude, s.r_ned, x);
}

template <class T>
void pack_derivative(const Derivative<T>& d, T* x_dot) {
  pack_state(d.v_body_dot, d.omega_body_dot, d.attitude_dot, d.r_ned_dot, x_dot);
}

}  // namespace helix::vehicle
