// The offboard logic of helix-px4-bridge, apart from DDS and clocks: what to send PX4 at time t
// from the plan held, PX4's newest odometry and the user's request. Streaming, it sends a
// trajectory_setpoint every setpoint period, the plan's goal at the vehicle's closest point
// (64)-(65) (control/closest_point.hpp, the tracking controller's law) interpolated between the
// two samples of its segment, and an offboard_control_mode (position, velocity, acceleration) as
// the proof of life. It stops sending both, deliberately, when the vehicle reaches the plan's end
// or the odometry is lost, refused or stamped on another clock: PX4's own offboard-loss failsafe
// (COM_OF_LOSS_T) then takes over. A stop is latched: only a new start() resumes, at the closest
// point. Optionally (never by default) it asks PX4 for offboard mode and arming once the stream
// has run for `offboard_delay`, as PX4 accepts offboard only with setpoints already streaming.
//
// Hard real time like Smoother: the plan's buffer is allocated at construction; set_plan()
// copies into it and update() allocates nothing, never throws and does bounded work.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "control/closest_point.hpp"
#include "px4/odometry.hpp"
#include "px4/setpoint.hpp"
#include "smoother/plan.hpp"

namespace helix::px4 {

// VehicleCommand's commands and parameters the bridge uses (PX4 v1.15 VehicleCommand.msg,
// commander's px4_custom_mode.h).
inline constexpr std::uint32_t kCommandDoSetMode = 176;  // param1 1 (custom), param2 main mode
inline constexpr std::uint32_t kCommandArmDisarm = 400;  // param1 1 arm, 0 disarm
inline constexpr float kCustomModeEnabled = 1.0F;        // VEHICLE_MODE_FLAG_CUSTOM_MODE_ENABLED
inline constexpr float kCustomMainModeOffboard = 6.0F;   // PX4_CUSTOM_MAIN_MODE_OFFBOARD
inline constexpr std::uint8_t kNavStateOffboard = 14;    // VehicleStatus NAVIGATION_STATE_OFFBOARD
inline constexpr std::uint8_t kArmingStateArmed = 2;     // VehicleStatus ARMING_STATE_ARMED

struct BridgeConfig {
  std::size_t max_samples = 65536;    // plan capacity (a 20 min plan at 50 Hz)
  double setpoint_period = 0.02;      // s: trajectory_setpoint at 50 Hz
  double proof_of_life_period = 0.1;  // s: offboard_control_mode at 10 Hz (PX4 needs > 2 Hz)
  double odometry_timeout = 0.3;      // s: odometry older (or newer) than this stops the stream
  int closest_point_steps = 64;       // moves of the closest-point walk per update
  bool switch_to_offboard = false;    // ask PX4 for offboard mode and arming (never by default)
  double offboard_delay = 1.0;        // s of streaming before that request
};

enum class BridgeState : std::uint8_t {
  kIdle,             // not asked to fly: nothing is sent
  kStreaming,        // setpoints and proof of life sent
  kPlanEnded,        // the vehicle reached the plan's end: stopped
  kOdometryLost,     // no odometry for odometry_timeout, or stamped on another clock: stopped
  kOdometryRefused,  // the newest odometry unusable (frame, NaN, quaternion): stopped
  kStopped,          // the user asked to stop
};
const char* to_string(BridgeState state);

struct VehicleCommand {
  std::uint32_t command = 0;
  float param1 = 0.0F;
  float param2 = 0.0F;
};

struct BridgeOutput {
  BridgeState state = BridgeState::kIdle;
  std::array<char, 160> reason{};  // why the stream is not running; "" while streaming
  bool send_setpoint = false;
  TrajectorySetpoint setpoint;
  bool send_proof_of_life = false;
  std::size_t command_count = 0;  // commands[0 .. command_count) to send now
  std::array<VehicleCommand, 2> commands{};
  control::ClosestPoint closest;  // on the plan, of the last update that streamed
};

// Why a call was refused; "" when accepted.
struct BridgeResult {
  std::array<char, 160> reason{};
  bool ok() const { return reason[0] == '\0'; }
};

class OffboardBridge {
 public:
  explicit OffboardBridge(const BridgeConfig& config = {});

  // Holds `samples` (evenly spaced goal samples, at least 2, at most max_samples); while
  // streaming, the new plan takes over at its closest point. Refused plans leave the held one.
  BridgeResult set_plan(std::span<const smoother::GoalSample> samples);
  // The estimate of one odometry sample, kept as the newest (a refused one too: it stops a
  // running stream at the next update).
  const VehicleEstimate& on_odometry(const Odometry& odometry);
  // The user's request to fly the plan held from its closest point at time t [s, UTC]; refused
  // without a plan or with no usable odometry of the last odometry_timeout.
  BridgeResult start(double t);
  // The user's request to stop streaming (PX4's failsafe takes over).
  void stop();
  // What to send at time t [s, UTC]; call at least every setpoint period.
  const BridgeOutput& update(double t);

  const BridgeOutput& output() const { return out_; }
  BridgeState state() const { return out_.state; }
  bool has_plan() const { return samples_.size() >= 2; }
  std::span<const smoother::GoalSample> plan() const { return samples_; }
  const BridgeConfig& config() const { return config_; }

 private:
  const char* odometry_problem(double t);
  void halt(BridgeState state, const char* reason);

  BridgeConfig config_;
  std::vector<smoother::GoalSample> samples_;
  VehicleEstimate estimate_;
  bool have_estimate_ = false;
  std::array<char, 160> problem_{};
  BridgeOutput out_;
  std::size_t hint_ = 0;
  double started_ = 0.0, next_setpoint_ = 0.0, next_proof_of_life_ = 0.0;
  bool commanded_ = false;
};

}  // namespace helix::px4
