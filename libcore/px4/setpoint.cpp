#include "px4/setpoint.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "kinematics/angle.hpp"
#include "kinematics/euler.hpp"

namespace helix::px4 {

namespace {

std::array<float, 3> floats(const smoother::Vec3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

}  // namespace

std::optional<TrajectorySetpoint> setpoint_of(std::span<const smoother::GoalSample> samples,
                                              std::size_t k, std::uint64_t timestamp_us) {
  if (k >= samples.size()) return std::nullopt;
  const smoother::GoalSample& g = samples[k];
  const std::size_t before = k == 0 ? 0 : k - 1;
  const std::size_t after = k + 1 < samples.size() ? k + 1 : k;
  const double dt = samples[after].t - samples[before].t;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const smoother::Vec3d euler_rates =
      kinematics::euler321_rates_from_body_rates(g.attitude.theta, g.attitude.phi) * g.omega_body;
  TrajectorySetpoint s;
  s.timestamp_us = timestamp_us;
  s.position = floats(g.r_ned);
  s.velocity = floats(g.v_ned);
  s.acceleration = dt > 0.0 ? floats((samples[after].v_ned - samples[before].v_ned) / dt)
                            : std::array<float, 3>{nan, nan, nan};
  s.jerk = {nan, nan, nan};
  s.yaw = static_cast<float>(kinematics::wrap_angle(g.attitude.psi));
  s.yawspeed = static_cast<float>(euler_rates.x());
  return s;
}

}  // namespace helix::px4
