// In-flight (and on-ground) alignment: the attitude from one IMU sample, the GNSS velocity and a
// heading, assuming the vehicle flies a trim (eqs 10-20: constant body velocity, so the inertial
// acceleration is a = omega_ned x v_ned, eq 19 differentiated). alpha solves
//   alpha f = a - g  (the specific force, a direction)  with  yaw(alpha) = psi,
// by a fixed point on a (a depends on alpha through omega_ned = alpha omega_body), each step in
// closed form: roll from the lateral component, then pitch in the x-z plane (docs/estimator.md).
// In hover or on the ground a = 0 and this is the usual accelerometer levelling.
#pragma once

#include "estimator/error_state.hpp"

namespace helix::estimator {

struct Alignment {
  Quaternion attitude = Quaternion::Identity();
  int iterations = 0;
  std::array<char, 96> reason{};  // NUL-terminated, empty when ok
  bool ok() const { return reason[0] == '\0'; }
};

// `heading_age` = t(IMU sample) - t(heading) s: the heading is carried forward by the yaw rate.
Alignment align_in_trim(const Vec3& omega_body, const Vec3& specific_force_body, const Vec3& v_ned,
                        double heading, double heading_age, const Vec3& gravity_ned);

}  // namespace helix::estimator
