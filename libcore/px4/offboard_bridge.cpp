#include "px4/offboard_bridge.hpp"

#include <cmath>
#include <cstdio>

#include "kinematics/angle.hpp"

namespace helix::px4 {

namespace {

template <std::size_t N>
void say(std::array<char, N>& out, const char* format, double a = 0.0, double b = 0.0) {
  std::snprintf(out.data(), out.size(), format, a, b);
}

std::array<float, 3> lerp(const std::array<float, 3>& a, const std::array<float, 3>& b, float nu) {
  return {a[0] + nu * (b[0] - a[0]), a[1] + nu * (b[1] - a[1]), a[2] + nu * (b[2] - a[2])};
}

// The setpoint at r* = (1 - nu) r_i* + nu r_{i+1}* (64a): every field interpolated as r*, the
// yaw the short way round.
TrajectorySetpoint setpoint_at(std::span<const smoother::GoalSample> samples,
                               const control::ClosestPoint& c, std::uint64_t timestamp_us) {
  const TrajectorySetpoint a = *setpoint_of(samples, c.index, timestamp_us);
  const TrajectorySetpoint b = *setpoint_of(samples, c.index + 1, timestamp_us);
  const auto nu = static_cast<float>(c.nu);
  TrajectorySetpoint s = a;
  s.position = lerp(a.position, b.position, nu);
  s.velocity = lerp(a.velocity, b.velocity, nu);
  s.acceleration = lerp(a.acceleration, b.acceleration, nu);
  s.yaw = static_cast<float>(
      kinematics::wrap_angle(a.yaw + nu * kinematics::wrap_angle(double{b.yaw} - a.yaw)));
  s.yawspeed = a.yawspeed + nu * (b.yawspeed - a.yawspeed);
  return s;
}

bool finite(const smoother::Vec3d& v) { return v.allFinite(); }

}  // namespace

const char* to_string(BridgeState state) {
  switch (state) {
    case BridgeState::kIdle:
      return "IDLE";
    case BridgeState::kStreaming:
      return "STREAMING";
    case BridgeState::kPlanEnded:
      return "PLAN_ENDED";
    case BridgeState::kOdometryLost:
      return "ODOMETRY_LOST";
    case BridgeState::kOdometryRefused:
      return "ODOMETRY_REFUSED";
    case BridgeState::kStopped:
      return "STOPPED";
  }
  return "?";
}

OffboardBridge::OffboardBridge(const BridgeConfig& config) : config_(config) {
  samples_.reserve(config_.max_samples);
  say(out_.reason, "not asked to fly");
}

BridgeResult OffboardBridge::set_plan(std::span<const smoother::GoalSample> samples) {
  BridgeResult r;
  if (samples.size() < 2) {
    say(r.reason, "a plan needs at least 2 goal samples, this one has %.0f",
        static_cast<double>(samples.size()));
    return r;
  }
  if (samples.size() > config_.max_samples) {
    say(r.reason, "the plan's %.0f goal samples exceed the bridge's capacity of %.0f",
        static_cast<double>(samples.size()), static_cast<double>(config_.max_samples));
    return r;
  }
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const smoother::GoalSample& g = samples[k];
    if (!std::isfinite(g.t) || !finite(g.r_ned) || !finite(g.v_ned) || !finite(g.omega_body) ||
        !std::isfinite(g.attitude.psi) || !std::isfinite(g.attitude.theta) ||
        !std::isfinite(g.attitude.phi)) {
      say(r.reason, "goal sample %.0f is not finite", static_cast<double>(k));
      return r;
    }
    if (k > 0 && !(g.t > samples[k - 1].t)) {
      say(r.reason, "goal sample %.0f is not after the one before (t = %.6g s)",
          static_cast<double>(k), g.t);
      return r;
    }
  }
  samples_.assign(samples.begin(), samples.end());
  hint_ = 0;
  return r;
}

const VehicleEstimate& OffboardBridge::on_odometry(const Odometry& odometry) {
  estimate_ = estimate_of(odometry);
  have_estimate_ = true;
  return estimate_;
}

// Why the newest odometry cannot be flown on at time t, or nullptr.
const char* OffboardBridge::odometry_problem(double t) {
  if (!have_estimate_) {
    say(problem_, "no odometry from PX4 yet (rt/fmu/out/vehicle_odometry)");
    return problem_.data();
  }
  if (!estimate_.ok()) {
    std::snprintf(problem_.data(), problem_.size(), "odometry refused: %s",
                  estimate_.reason.data());
    return problem_.data();
  }
  const double age = t - estimate_.t;
  if (age > 1e6 || age < -1e6) {
    say(problem_,
        "odometry stamped %.3g s from our UTC clock: PX4's boot time? (set UXRCE_DDS_SYNCT=1)",
        age);
    return problem_.data();
  }
  if (age > config_.odometry_timeout) {
    say(problem_, "no odometry for %.3f s (limit %.3f s)", age, config_.odometry_timeout);
    return problem_.data();
  }
  if (age < -config_.odometry_timeout) {
    say(problem_, "odometry stamped %.3f s ahead of our clock: are the hosts' clocks synchronized?",
        -age);
    return problem_.data();
  }
  return nullptr;
}

BridgeResult OffboardBridge::start(double t) {
  BridgeResult r;
  if (!has_plan()) {
    say(r.reason, "no plan held");
    return r;
  }
  if (const char* problem = odometry_problem(t)) {
    std::snprintf(r.reason.data(), r.reason.size(), "%s", problem);
    return r;
  }
  if (out_.state == BridgeState::kStreaming) return r;
  out_.state = BridgeState::kStreaming;
  out_.reason[0] = '\0';
  hint_ = 0;
  started_ = t;
  next_setpoint_ = t;
  next_proof_of_life_ = t;
  commanded_ = false;
  return r;
}

void OffboardBridge::stop() {
  if (out_.state == BridgeState::kStreaming) halt(BridgeState::kStopped, "stopped on request");
}

void OffboardBridge::halt(BridgeState state, const char* reason) {
  out_.state = state;
  std::snprintf(out_.reason.data(), out_.reason.size(), "%s", reason);
}

const BridgeOutput& OffboardBridge::update(double t) {
  out_.send_setpoint = false;
  out_.send_proof_of_life = false;
  out_.command_count = 0;
  if (out_.state != BridgeState::kStreaming) return out_;
  if (const char* problem = odometry_problem(t)) {
    halt(estimate_.ok() ? BridgeState::kOdometryLost : BridgeState::kOdometryRefused, problem);
    return out_;
  }
  out_.closest =
      control::closest_point(samples_, estimate_.r_ned, hint_, config_.closest_point_steps);
  hint_ = out_.closest.index;
  if (out_.closest.at_end) {
    halt(BridgeState::kPlanEnded,
         "the plan's end reached: proof of life stopped, PX4's "
         "offboard-loss failsafe (COM_OF_LOSS_T) takes over");
    return out_;
  }
  if (t >= next_setpoint_) {
    out_.send_setpoint = true;
    out_.setpoint = setpoint_at(samples_, out_.closest, microseconds_of(t));
    next_setpoint_ += config_.setpoint_period;
    if (next_setpoint_ <= t) next_setpoint_ = t + config_.setpoint_period;
  }
  if (t >= next_proof_of_life_) {
    out_.send_proof_of_life = true;
    next_proof_of_life_ += config_.proof_of_life_period;
    if (next_proof_of_life_ <= t) next_proof_of_life_ = t + config_.proof_of_life_period;
  }
  if (config_.switch_to_offboard && !commanded_ && t >= started_ + config_.offboard_delay) {
    out_.commands[0] = {kCommandDoSetMode, kCustomModeEnabled, kCustomMainModeOffboard};
    out_.commands[1] = {kCommandArmDisarm, 1.0F, 0.0F};
    out_.command_count = 2;
    commanded_ = true;
  }
  return out_;
}

}  // namespace helix::px4
