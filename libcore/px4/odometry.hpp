// PX4's vehicle_odometry (px4_msgs VehicleOdometry, PX4 v1.15) as helix's vehicle estimate.
// PX4's body frame FRD is helix's body frame B (x forward, y right, z down); q = (w, x, y, z)
// rotates FRD to the pose frame, so in NED it is the attitude tensor alpha of eq (13)
// (v_ned = alpha v_body), given here as Euler 3-2-1 angles. Only NED poses are accepted (an FRD
// world frame has an arbitrary heading helix cannot plan in); the velocity may be NED or body FRD.
#pragma once

#include <array>
#include <cstdint>

#include "kinematics/euler.hpp"
#include "smoother/plan.hpp"

namespace helix::px4 {

using smoother::Vec3d;

// VehicleOdometry's frame constants.
inline constexpr std::uint8_t kPoseFrameUnknown = 0;
inline constexpr std::uint8_t kPoseFrameNed = 1;
inline constexpr std::uint8_t kPoseFrameFrd = 2;
inline constexpr std::uint8_t kVelocityFrameUnknown = 0;
inline constexpr std::uint8_t kVelocityFrameNed = 1;
inline constexpr std::uint8_t kVelocityFrameFrd = 2;
inline constexpr std::uint8_t kVelocityFrameBodyFrd = 3;

// The VehicleOdometry fields the bridge reads, as PX4 sends them.
struct Odometry {
  std::uint64_t timestamp_sample_us = 0;  // us; the Agent host's UTC with UXRCE_DDS_SYNCT=1
  std::uint8_t pose_frame = kPoseFrameUnknown;
  std::array<float, 3> position{};  // m, in pose_frame
  std::array<float, 4> q{};         // w, x, y, z: FRD body to pose_frame
  std::uint8_t velocity_frame = kVelocityFrameUnknown;
  std::array<float, 3> velocity{};          // m/s, in velocity_frame
  std::array<float, 3> angular_velocity{};  // rad/s, body FRD
};

enum class OdometryStatus : std::uint8_t {
  kOk,
  kUnsupportedPoseFrame,      // not NED
  kUnsupportedVelocityFrame,  // neither NED nor body FRD
  kNotFinite,                 // a NaN ("invalid/unknown" in PX4) or infinite field
  kNotUnitQuaternion,         // |q| off 1 by more than kUnitTolerance
};

// |q| must be within this of 1 (float32 rounding of a unit quaternion is ~1e-7).
inline constexpr double kUnitTolerance = 1e-3;

struct VehicleEstimate {
  OdometryStatus status = OdometryStatus::kOk;
  std::array<char, 96> reason{};  // why not kOk, "" when kOk
  double t = 0.0;                 // s, UTC: timestamp_sample
  Vec3d r_ned = Vec3d::Zero();
  Vec3d v_ned = Vec3d::Zero();
  Vec3d v_body = Vec3d::Zero();
  Vec3d omega_body = Vec3d::Zero();
  kinematics::Euler321<double> attitude;
  bool ok() const { return status == OdometryStatus::kOk; }
};

// The estimate of one odometry sample; never throws, allocates nothing.
VehicleEstimate estimate_of(const Odometry& odometry);

// PX4 microseconds as seconds, and seconds as PX4 microseconds (rounded; 0, which PX4 reads as
// "stamp it on arrival", for a negative, non-finite or over-range time).
double seconds_of(std::uint64_t us);
std::uint64_t microseconds_of(double seconds);

}  // namespace helix::px4
