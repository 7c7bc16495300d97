#include "estimator/alignment.hpp"

#include <cmath>
#include <cstdio>

#include "kinematics/euler.hpp"

namespace helix::estimator {

namespace {

// Roll and pitch with alpha = R_z(psi) R_y(theta) R_x(phi) taking the direction of f to that of
// d (NED); the branch nearer to upright.
kinematics::Euler321<double> tilt(const Vec3& f, const Vec3& d, double psi) {
  const Vec3 fu = f.normalized();
  const Vec3 du = kinematics::rotation_about_down(-psi) * d.normalized();
  // (R_x(phi) f)_y = f_y cos phi - f_z sin phi = A cos(phi + delta) = d_y.
  const double a = std::hypot(fu.y(), fu.z());
  const double delta = std::atan2(fu.z(), fu.y());
  const double c = a > 0.0 ? std::max(-1.0, std::min(1.0, du.y() / a)) : 0.0;
  const double root = std::acos(c);
  const double phi_1 = kinematics::wrap_angle(root - delta);
  const double phi_2 = kinematics::wrap_angle(-root - delta);
  const double phi = std::abs(phi_1) <= std::abs(phi_2) ? phi_1 : phi_2;
  // w = R_x(phi) f, then R_y(theta) turns (w_x, w_z) onto (d_x, d_z).
  const double w_x = fu.x();
  const double w_z = fu.y() * std::sin(phi) + fu.z() * std::cos(phi);
  const double theta = std::atan2(w_z * du.x() - w_x * du.z(), w_x * du.x() + w_z * du.z());
  return kinematics::Euler321<double>{psi, theta, phi};
}

}  // namespace

Alignment align_in_trim(const Vec3& omega_body, const Vec3& specific_force_body, const Vec3& v_ned,
                        double heading, double heading_age, const Vec3& gravity_ned) {
  Alignment out;
  if (specific_force_body.norm() < 0.5 * gravity_ned.norm()) {
    std::snprintf(out.reason.data(), out.reason.size(),
                  "specific force %.3g m/s^2 too small to level on", specific_force_body.norm());
    return out;
  }
  kinematics::Euler321<double> e{heading, 0.0, 0.0};
  Mat3 alpha = kinematics::dcm_from_euler321(e);
  for (out.iterations = 1; out.iterations <= 20; ++out.iterations) {
    const Vec3 omega_ned = alpha * omega_body;
    const Vec3 d = omega_ned.cross(v_ned) - gravity_ned;
    // The heading carried to the sample's instant: psi' = (q sin phi + r cos phi) / cos theta.
    const Vec3 rates = kinematics::euler321_rates_from_body_rates(e.theta, e.phi) * omega_body;
    const double psi = kinematics::wrap_angle(heading + rates.x() * heading_age);
    const kinematics::Euler321<double> next = tilt(specific_force_body, d, psi);
    const double change = std::abs(next.theta - e.theta) + std::abs(next.phi - e.phi) +
                          std::abs(kinematics::wrap_angle(next.psi - e.psi));
    e = next;
    alpha = kinematics::dcm_from_euler321(e);
    if (change < 1e-15) {
      break;
    }
  }
  out.attitude = Quaternion(alpha).normalized();
  return out;
}

}  // namespace helix::estimator
