// The one place where PX4's DDS types (idl/px4, px4_msgs of PX4 v1.15) cross to libcore/px4's
// plain structs and to helix's contract: field for field, no arithmetic beyond float/double.
#pragma once

#include <cstdint>
#include <string>

#include "px4/offboard_bridge.hpp"
#include "px4_msgs.h"
#include "vehicle.h"

namespace helix::px4_bridge {

namespace msgs = px4_msgs::msg::dds_;

px4::Odometry from_dds(const msgs::VehicleOdometry_& o);

void to_dds(const px4::TrajectorySetpoint& s, msgs::TrajectorySetpoint_& out);

// The proof of life for a trajectory_setpoint of position, velocity and acceleration.
msgs::OffboardControlMode_ proof_of_life(std::uint64_t timestamp_us);

// Who the bridge addresses on the vehicle, and who it says it is (MAVLink ids).
struct CommandTarget {
  std::uint8_t target_system = 1;     // PX4's MAV_SYS_ID
  std::uint8_t target_component = 1;  // PX4's component (autopilot)
  std::uint8_t source_system = 1;
  std::uint16_t source_component = 191;  // MAV_COMP_ID_ONBOARD_COMPUTER
};
msgs::VehicleCommand_ to_dds(const px4::VehicleCommand& c, const CommandTarget& target,
                             std::uint64_t timestamp_us);

// PX4's odometry (EKF2) as helix's state estimate: VALID, the position and velocity variances
// as a diagonal covariance labelled r_ned.* and v_ned.*, PX4's quaternion as attitude_quaternion.
void to_idl(const px4::VehicleEstimate& e, const msgs::VehicleOdometry_& o,
            const std::string& vehicle_id, std::uint64_t sequence, helix::StateEstimate& out);

}  // namespace helix::px4_bridge
