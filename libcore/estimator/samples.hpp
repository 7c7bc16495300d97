// The estimator's inputs: one plain struct per sensor of the vehicle contract (idl/vehicle.idl,
// docs/vehicle-contract.md), filled by services/convert from the topic samples (or directly from
// the simulator in the in-process evaluation). Units SI, NED and body axes as in the contract.
#pragma once

#include <array>
#include <cstdint>

#include "kinematics/types.hpp"

namespace helix::estimator {

using Vec3 = kinematics::Vec3<double>;

// What every topic sample carries besides its measurement: who sent it, in which contract
// version, when it was measured and its place in the writer's sequence.
struct SampleHeader {
  std::array<char, 65> vehicle_id{};  // NUL-terminated copy of the string<64> field
  std::uint32_t schema_version = 0;
  double stamp = 0.0;          // s, the instant the measurement refers to, on the run's time base
  std::uint64_t sim_step = 0;  // SimClock step; 0 outside simulation
  std::uint64_t sequence_number = 0;  // +1 per sample of the writer
};

// Specific force (non-gravitational acceleration) and angular rate, body axes, at the CG.
struct ImuSample {
  SampleHeader header;
  Vec3 specific_force_body = Vec3::Zero();  // m/s^2
  Vec3 omega_body = Vec3::Zero();           // rad/s
};

enum class GnssFix : std::uint8_t { kNone, k2d, k3d, kDgnss, kRtkFloat, kRtkFixed };

// Position and velocity of the antenna, NED about the deployment's origin, with the receiver's
// 1-sigma accuracies (0 or non-finite: use the configured ones).
struct GnssSample {
  SampleHeader header;
  GnssFix fix = GnssFix::kNone;
  Vec3 r_ned = Vec3::Zero();        // m
  Vec3 v_ned = Vec3::Zero();        // m/s
  Vec3 r_ned_sigma = Vec3::Zero();  // m
  Vec3 v_ned_sigma = Vec3::Zero();  // m/s
};

// True heading psi of b1 from North, positive East, (-pi, pi] (magnetic + declination).
struct HeadingSample {
  SampleHeader header;
  bool heading_valid = false;
  double heading = 0.0;        // rad
  double heading_sigma = 0.0;  // rad, 0 or non-finite: the configured one
};

// Pitot-static air data: true airspeed |v - wind| and barometric altitude (positive up).
struct AirDataSample {
  SampleHeader header;
  bool airspeed_valid = false;
  double airspeed = 0.0;       // m/s
  double baro_altitude = 0.0;  // m
};

}  // namespace helix::estimator
