// The transcription state X = (v_body, omega_body, phi, theta, psi, r_ned, u) of problem (26):
// the 12 vehicle states of (26b-26e), packed as vehicle/state_vector.hpp packs them, plus the 4
// controls carried as states (26k, 26p).
#pragma once

#include <Eigen/Core>

#include "vehicle/model.hpp"
#include "vehicle/state_vector.hpp"

namespace helix::primitives {

inline constexpr int kNx = vehicle::kStateSize;  // vehicle states
inline constexpr int kNu = 4;                    // controls (A1, B1, theta0_mr, theta0_tr)
inline constexpr int kNz = kNx + kNu;

namespace ix {
using namespace vehicle::state_index;
inline constexpr int kU = kNx;
}  // namespace ix

using StateVec = Eigen::Matrix<double, kNz, 1>;
using RateVec = Eigen::Matrix<double, kNu, 1>;

template <class T>
vehicle::State<T> state_of(const T* z) {
  return vehicle::unpack_state(z);
}

template <class T>
vehicle::Controls<T> controls_of(const T* z) {
  return vehicle::Controls<T>{z[ix::kU], z[ix::kU + 1], z[ix::kU + 2], z[ix::kU + 3]};
}

// x_dot of the 12 vehicle states (26b-26e) at z = (x, u).
template <class T>
void vehicle_rates(const vehicle::VehicleParams& p, const vehicle::Environment& env, const T* z,
                   T* xdot, vehicle::Outputs<T>* out) {
  vehicle::pack_derivative(vehicle::evaluate(p, state_of(z), controls_of(z), env, out), xdot);
}

inline StateVec pack(const vehicle::State<double>& x, const vehicle::Controls<double>& u) {
  StateVec z;
  vehicle::pack_state(x, z.data());
  z(ix::kU) = u.a1;
  z(ix::kU + 1) = u.b1;
  z(ix::kU + 2) = u.theta0_mr;
  z(ix::kU + 3) = u.theta0_tr;
  return z;
}

}  // namespace helix::primitives
