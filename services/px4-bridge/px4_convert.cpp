#include "px4_convert.hpp"

#include <array>
#include <cstddef>

#include "common_convert.hpp"

namespace helix::px4_bridge {

px4::Odometry from_dds(const msgs::VehicleOdometry_& o) {
  px4::Odometry out;
  out.timestamp_sample_us = o.timestamp_sample();
  out.pose_frame = o.pose_frame();
  out.position = o.position();
  out.q = o.q();
  out.velocity_frame = o.velocity_frame();
  out.velocity = o.velocity();
  out.angular_velocity = o.angular_velocity();
  return out;
}

void to_dds(const px4::TrajectorySetpoint& s, msgs::TrajectorySetpoint_& out) {
  out.timestamp(s.timestamp_us);
  out.position(s.position);
  out.velocity(s.velocity);
  out.acceleration(s.acceleration);
  out.jerk(s.jerk);
  out.yaw(s.yaw);
  out.yawspeed(s.yawspeed);
}

msgs::OffboardControlMode_ proof_of_life(std::uint64_t timestamp_us) {
  msgs::OffboardControlMode_ m;
  m.timestamp(timestamp_us);
  m.position(true);
  m.velocity(true);
  m.acceleration(true);
  m.attitude(false);
  m.body_rate(false);
  m.thrust_and_torque(false);
  m.direct_actuator(false);
  return m;
}

msgs::VehicleCommand_ to_dds(const px4::VehicleCommand& c, const CommandTarget& target,
                             std::uint64_t timestamp_us) {
  msgs::VehicleCommand_ m;
  m.timestamp(timestamp_us);
  m.param1(c.param1);
  m.param2(c.param2);
  m.param3(0.0F);
  m.param4(0.0F);
  m.param5(0.0);
  m.param6(0.0);
  m.param7(0.0F);
  m.command(c.command);
  m.target_system(target.target_system);
  m.target_component(target.target_component);
  m.source_system(target.source_system);
  m.source_component(target.source_component);
  m.confirmation(0);
  m.from_external(true);
  return m;
}

void to_idl(const px4::VehicleEstimate& e, const msgs::VehicleOdometry_& o,
            const std::string& vehicle_id, std::uint64_t sequence, helix::StateEstimate& out) {
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(vehicle_id);
  out.stamp(convert::to_idl_time(e.t));
  out.sim_step(0);
  out.sequence_number(sequence);
  out.status(e.ok() ? helix::ESTIMATOR_STATUS_VALID : helix::ESTIMATOR_STATUS_INVALID);
  out.r_ned(convert::to_idl(e.r_ned));
  out.v_ned(convert::to_idl(e.v_ned));
  out.v_body(convert::to_idl(e.v_body));
  out.omega_body(convert::to_idl(e.omega_body));
  out.attitude(convert::to_idl(e.attitude));
  helix::Quaternion q;
  q.w(o.q()[0]);
  q.x(o.q()[1]);
  q.y(o.q()[2]);
  q.z(o.q()[3]);
  out.attitude_quaternion(q);
  out.load_factor(0.0);  // not estimated (the contract fills those with 0): no specific force
  constexpr std::size_t kN = 6;
  static const std::array<const char*, kN> kLabels = {"r_ned.x", "r_ned.y", "r_ned.z",
                                                      "v_ned.x", "v_ned.y", "v_ned.z"};
  out.n(kN);
  out.covariance_labels().resize(kN);
  out.covariance().assign(kN * kN, 0.0);
  for (std::size_t i = 0; i < kN; ++i) {
    out.covariance_labels()[i] = kLabels[i];
    out.covariance()[i * (kN + 1)] =
        i < 3 ? o.position_variance()[i] : o.velocity_variance()[i - 3];
  }
}

}  // namespace helix::px4_bridge
