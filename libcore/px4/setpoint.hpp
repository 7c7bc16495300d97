// A plan's goal sample as PX4's trajectory_setpoint (px4_msgs TrajectorySetpoint, PX4 v1.15):
// what PX4's own position and attitude loops are asked to fly in offboard mode. NED position and
// velocity of the goal sample; the acceleration its central difference over the neighbouring
// samples (one-sided at the plan's ends);
// yaw the goal's psi and yawspeed its rate psi_dot = (q sin phi + r cos phi) / cos theta (eq 26e);
// jerk not given (NaN: PX4 logs it only).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "smoother/plan.hpp"

namespace helix::px4 {

struct TrajectorySetpoint {
  std::uint64_t timestamp_us = 0;  // UTC us, or 0: PX4 stamps it on arrival
  std::array<float, 3> position{};
  std::array<float, 3> velocity{};
  std::array<float, 3> acceleration{};
  std::array<float, 3> jerk{};
  float yaw = 0.0F;       // rad, -pi..pi
  float yawspeed = 0.0F;  // rad/s about NED z
};

// The setpoint of goal sample k of `samples` (evenly spaced in t), none when k is past the
// end; a plan of one sample has no acceleration (NaN: not fed forward). Allocates nothing.
std::optional<TrajectorySetpoint> setpoint_of(std::span<const smoother::GoalSample> samples,
                                              std::size_t k, std::uint64_t timestamp_us);

}  // namespace helix::px4
