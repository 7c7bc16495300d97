#include "px4/odometry.hpp"

#include <cmath>
#include <cstdio>

namespace helix::px4 {

namespace {

bool finite(const std::array<float, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

Vec3d vec(const std::array<float, 3>& v) { return {v[0], v[1], v[2]}; }

VehicleEstimate refuse(OdometryStatus status, const char* text) {
  VehicleEstimate e;
  e.status = status;
  std::snprintf(e.reason.data(), e.reason.size(), "%s", text);
  return e;
}

VehicleEstimate refuse(OdometryStatus status, const char* what, double value) {
  VehicleEstimate e;
  e.status = status;
  std::snprintf(e.reason.data(), e.reason.size(), what, value);
  return e;
}

}  // namespace

VehicleEstimate estimate_of(const Odometry& o) {
  if (o.pose_frame != kPoseFrameNed) {
    return refuse(OdometryStatus::kUnsupportedPoseFrame,
                  "vehicle_odometry pose_frame %.0f is not NED (1)", o.pose_frame);
  }
  if (o.velocity_frame != kVelocityFrameNed && o.velocity_frame != kVelocityFrameBodyFrd) {
    return refuse(OdometryStatus::kUnsupportedVelocityFrame,
                  "vehicle_odometry velocity_frame %.0f is neither NED (1) nor body FRD (3)",
                  o.velocity_frame);
  }
  if (!finite(o.position) || !finite(o.velocity) || !finite(o.angular_velocity) ||
      !std::isfinite(o.q[0]) || !std::isfinite(o.q[1]) || !std::isfinite(o.q[2]) ||
      !std::isfinite(o.q[3])) {
    return refuse(OdometryStatus::kNotFinite,
                  "vehicle_odometry has a NaN (PX4: invalid) or infinite position, q, velocity "
                  "or rate");
  }
  const double w = o.q[0], x = o.q[1], y = o.q[2], z = o.q[3];
  const double norm = std::sqrt(w * w + x * x + y * y + z * z);
  if (std::abs(norm - 1.0) > kUnitTolerance) {
    return refuse(OdometryStatus::kNotUnitQuaternion,
                  "vehicle_odometry q is not a unit quaternion: |q| = %.6f", norm);
  }
  const double a = w / norm, b = x / norm, c = y / norm, d = z / norm;
  // The rotation matrix of (a, b, c, d): FRD body components to NED components, alpha of eq (13).
  kinematics::Mat3<double> alpha;
  alpha << a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c),  //
      2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b),       //
      2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d;
  VehicleEstimate e;
  e.t = seconds_of(o.timestamp_sample_us);
  e.r_ned = vec(o.position);
  e.omega_body = vec(o.angular_velocity);
  e.attitude = kinematics::euler321_from_dcm(alpha);
  if (o.velocity_frame == kVelocityFrameNed) {
    e.v_ned = vec(o.velocity);
    e.v_body = alpha.transpose() * e.v_ned;
  } else {
    e.v_body = vec(o.velocity);
    e.v_ned = alpha * e.v_body;
  }
  return e;
}

double seconds_of(std::uint64_t us) {
  const std::uint64_t whole_seconds = us / 1000000U;  // exact, then the microseconds apart
  return static_cast<double>(whole_seconds) + 1e-6 * static_cast<double>(us % 1000000U);
}

std::uint64_t microseconds_of(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1.8e13) return 0;  // PX4: 0 = stamped on arrival
  return static_cast<std::uint64_t>(std::llround(seconds * 1e6));
}

}  // namespace helix::px4
