// helix-px4-bridge: a PX4 vehicle on helix's contract (docs/vehicle-contract.md), through PX4's
// uXRCE-DDS client and agent (PX4 v1.15 topics rt/[NS/]fmu/out|in/<topic>, idl/px4). PX4's
// odometry (EKF2) becomes helix/state_estimate; the vehicle's ACCEPTED planned trajectory is
// flown as offboard trajectory_setpoints at the closest point, with offboard_control_mode as the
// proof of life, from a TRACKING request on helix/control_mode_request until IDLE, the plan's
// end or lost odometry: then the proof of life stops and PX4's own offboard-loss failsafe
// (COM_OF_LOSS_T) takes over. vehicle_command (offboard mode, arm) only with
// --switch-to-offboard; nothing at all is sent to PX4 with --shadow. The logic is libcore's
// px4::OffboardBridge; this file owns the clock and the topics.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "common_convert.hpp"
#include "controlPubSubTypes.h"
#include "control_convert.hpp"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/service_main.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/wall_clock.hpp"
#include "plan_convert.hpp"
#include "planningPubSubTypes.h"
#include "px4/offboard_bridge.hpp"
#include "px4_convert.hpp"
#include "px4_msgsPubSubTypes.h"
#include "vehiclePubSubTypes.h"

namespace {

namespace hd = helix::dds;
namespace hc = helix::convert;
namespace px4 = helix::px4;
namespace msgs = px4_msgs::msg::dds_;
using helix::px4_bridge::CommandTarget;

struct Options : hd::VehicleServiceOptions {
  std::string px4_namespace;  // uxrce_dds_client start -n NS
  bool shadow = false;
  bool switch_to_offboard = false;
  std::string estimate = "px4";
  double odometry_timeout = 0.3;
  int target_system = 1;
  int target_component = 1;
};

// The contract's wall_stamp time base (UTC), what PX4 stamps in with UXRCE_DDS_SYNCT=1.
double utc_now() { return hc::from_idl_time(hd::wall_clock_now()); }

std::string px4_topic(const std::string& ns, const char* direction, const char* name) {
  return "rt/" + (ns.empty() ? std::string() : ns + "/") + "fmu/" + direction + "/" + name;
}

px4::BridgeConfig bridge_config(const Options& o) {
  px4::BridgeConfig c;
  c.odometry_timeout = o.odometry_timeout;
  c.switch_to_offboard = o.switch_to_offboard;
  return c;
}

class Px4Bridge {
 public:
  explicit Px4Bridge(const Options& o)
      : o_(o),
        bridge_(bridge_config(o)),
        participant_(hd::participant_options(o.dds, "helix-px4-bridge/" + o.vehicle_id)),
        health_(participant_, "helix-px4-bridge/" + o.vehicle_id, o.vehicle_id),
        odometry_reader_(participant_, px4_topic(o.px4_namespace, "out", "vehicle_odometry"),
                         std::string("px4.out.reader")),
        status_reader_(participant_, px4_topic(o.px4_namespace, "out", "vehicle_status"),
                       std::string("px4.out.reader")),
        ack_reader_(participant_, px4_topic(o.px4_namespace, "out", "vehicle_command_ack"),
                    std::string("px4.out.reader")),
        setpoint_writer_(participant_, px4_topic(o.px4_namespace, "in", "trajectory_setpoint"),
                         std::string("px4.in.writer")),
        mode_writer_(participant_, px4_topic(o.px4_namespace, "in", "offboard_control_mode"),
                     std::string("px4.in.writer")),
        command_writer_(participant_, px4_topic(o.px4_namespace, "in", "vehicle_command"),
                        std::string("px4.in.writer")),
        plan_reader_(participant_, helix::TOPIC_PLANNED_TRAJECTORY),
        request_reader_(participant_, helix::TOPIC_CONTROL_MODE_REQUEST),
        estimate_writer_(participant_, helix::TOPIC_STATE_ESTIMATE),
        status_writer_(participant_, helix::TOPIC_TRACKING_STATUS) {
    target_.target_system = static_cast<std::uint8_t>(o.target_system);
    target_.target_component = static_cast<std::uint8_t>(o.target_component);
  }

  int run() {
    health_.set_state(helix::HEALTH_STATE_STARTING, "waiting for PX4's odometry");
    std::cout << "helix-px4-bridge for '" << o_.vehicle_id << "' on domain "
              << participant_.domain_id() << ": PX4 on " << px4_topic(o_.px4_namespace, "*", "*")
              << (o_.shadow ? ", SHADOW (nothing sent to PX4)" : "")
              << (o_.switch_to_offboard ? ", switching PX4 to offboard and arming" : "")
              << std::endl;
    while (!hd::wait_for_shutdown(std::chrono::milliseconds(0))) {
      poll();
      step(utc_now());
      report();
    }
    std::cout << "stopping after " << setpoints_ << " setpoints" << std::endl;
    return 0;
  }

 private:
  // Blocks up to 1 ms on PX4's odometry (100 Hz), then drains every topic.
  void poll() {
    if (odometry_reader_.take(odometry_, std::chrono::milliseconds(1))) on_odometry();
    while (odometry_reader_.take(odometry_)) on_odometry();
    msgs::VehicleStatus_ status;
    while (status_reader_.take(status)) {
      have_status_ = true;
      nav_state_ = status.nav_state();
      armed_ = status.arming_state() == px4::kArmingStateArmed;
    }
    msgs::VehicleCommandAck_ ack;
    while (ack_reader_.take(ack)) {
      std::cout << "PX4 answered command " << ack.command() << ": result "
                << static_cast<int>(ack.result()) << " (0 accepted)" << std::endl;
    }
    helix::PlannedTrajectory plan;
    while (plan_reader_.take(plan)) {
      if (plan.vehicle_id().to_string() == o_.vehicle_id) on_plan(plan);
    }
    helix::ControlModeRequest request;
    while (request_reader_.take(request)) {
      if (request.vehicle_id().to_string() == o_.vehicle_id) on_request(request);
    }
  }

  void on_odometry() {
    const px4::VehicleEstimate& e = bridge_.on_odometry(helix::px4_bridge::from_dds(odometry_));
    have_odometry_ = true;
    odometry_arrived_ = std::chrono::steady_clock::now();
    if (o_.estimate != "px4") return;
    helix::px4_bridge::to_idl(e, odometry_, o_.vehicle_id, estimates_++, estimate_);
    estimate_writer_.write(estimate_);
  }

  void on_plan(const helix::PlannedTrajectory& plan) {
    std::string refused;
    try {
      const px4::BridgeResult r = bridge_.set_plan(hc::goal_samples_from_idl(plan));
      refused = r.reason.data();
    } catch (const std::exception& e) {
      refused = e.what();
    }
    plan_error_ =
        refused.empty() ? "" : "plan " + std::to_string(plan.request_id()) + " refused: " + refused;
    if (refused.empty()) plan_id_ = plan.request_id();
    std::cout << "plan " << plan.request_id() << ": "
              << (refused.empty() ? std::to_string(plan.samples().size()) + " samples"
                                  : plan_error_)
              << std::endl;
  }

  // TRACKING starts the stream at the closest point, IDLE stops it; PX4 flies its own loops,
  // so every other mode is refused. The request's id is echoed in the status.
  void on_request(const helix::ControlModeRequest& r) {
    std::string refused;
    try {
      const helix::control::ModeRequest m = hc::from_idl(r);
      if (m.mode == helix::control::ControlMode::kTracking) {
        if (r.trajectory_request_id() != helix::NO_ID && r.trajectory_request_id() != plan_id_) {
          refused = "plan " + std::to_string(r.trajectory_request_id()) + " is not the plan held";
        } else {
          refused = bridge_.start(utc_now()).reason.data();
        }
      } else if (m.mode == helix::control::ControlMode::kIdle) {
        bridge_.stop();
      } else {
        refused = "PX4 flies its own loops: the bridge takes TRACKING and IDLE only";
      }
    } catch (const std::exception& e) {
      refused = e.what();
    }
    request_id_ = r.request_id();
    request_error_ =
        refused.empty() ? "" : "request " + std::to_string(r.request_id()) + " refused: " + refused;
    std::cout << "request " << r.request_id() << " from '" << r.requester().to_string()
              << "': " << (refused.empty() ? "applied" : request_error_) << std::endl;
    publish_status(utc_now());
  }

  void step(double t) {
    const px4::BridgeOutput& out = bridge_.update(t);
    if (out.state != last_state_) {
      std::cout << "bridge " << px4::to_string(out.state)
                << (out.reason[0] != '\0' ? std::string(": ") + out.reason.data() : "")
                << std::endl;
      last_state_ = out.state;
      publish_status(t);
    }
    const std::uint64_t us = px4::microseconds_of(t);
    if (out.send_setpoint) {
      ++setpoints_;
      helix::px4_bridge::to_dds(out.setpoint, setpoint_);
      if (!o_.shadow) setpoint_writer_.write(setpoint_);
      if (o_.shadow && setpoints_ % 50 == 1) {
        std::cout << "shadow setpoint r_ned (" << out.setpoint.position[0] << ", "
                  << out.setpoint.position[1] << ", " << out.setpoint.position[2] << ") yaw "
                  << out.setpoint.yaw << std::endl;
      }
      publish_status(t);
    }
    if (out.send_proof_of_life && !o_.shadow) {
      mode_writer_.write(helix::px4_bridge::proof_of_life(us));
    }
    for (std::size_t i = 0; i < out.command_count && !o_.shadow; ++i) {
      command_writer_.write(helix::px4_bridge::to_dds(out.commands[i], target_, us));
      std::cout << "asked PX4 for command " << out.commands[i].command << " ("
                << out.commands[i].param1 << ", " << out.commands[i].param2 << ")" << std::endl;
    }
  }

  void publish_status(double t) {
    const px4::BridgeOutput& out = bridge_.output();
    const bool streaming = out.state == px4::BridgeState::kStreaming;
    status_.schema_version(helix::SCHEMA_VERSION);
    status_.vehicle_id(o_.vehicle_id);
    status_.stamp(hc::to_idl_time(t));
    status_.control_mode(streaming ? helix::CONTROL_MODE_TRACKING : helix::CONTROL_MODE_IDLE);
    status_.mode_request_id(request_id_);
    status_.trajectory_request_id(bridge_.has_plan() ? plan_id_ : helix::NO_ID);
    status_.trajectory_complete(out.state == px4::BridgeState::kPlanEnded);
    status_.closest_index(static_cast<std::uint32_t>(out.closest.index));
    status_.nu(out.closest.nu);
    if (bridge_.has_plan() && out.closest.index + 1 < bridge_.plan().size()) {
      const auto& p = bridge_.plan();
      status_.goal_t((1 - out.closest.nu) * p[out.closest.index].t +
                     out.closest.nu * p[out.closest.index + 1].t);
    }
    status_writer_.write(status_);
  }

  // ERROR while the odometry is lost or refused; DEGRADED with PX4's failsafe in charge (plan
  // ended, stopped), streaming to a PX4 not in offboard, a refusal, or idle without odometry.
  void report() {
    const px4::BridgeOutput& out = bridge_.output();
    helix::HealthState state = helix::HEALTH_STATE_OK;
    std::string reason;
    if (!have_odometry_) {
      state = helix::HEALTH_STATE_STARTING;
      reason =
          "waiting for PX4's odometry on " + px4_topic(o_.px4_namespace, "out", "vehicle_odometry");
    } else if (out.state == px4::BridgeState::kOdometryLost ||
               out.state == px4::BridgeState::kOdometryRefused) {
      state = helix::HEALTH_STATE_ERROR;
      reason = std::string("proof of life stopped, PX4's failsafe in charge: ") + out.reason.data();
    } else if (out.state == px4::BridgeState::kPlanEnded ||
               out.state == px4::BridgeState::kStopped) {
      state = helix::HEALTH_STATE_DEGRADED;
      reason = out.reason.data();
    } else if (const double silent = std::chrono::duration<double>(
                                         std::chrono::steady_clock::now() - odometry_arrived_)
                                         .count();
               silent > o_.odometry_timeout) {
      state = helix::HEALTH_STATE_DEGRADED;
      char text[96];
      std::snprintf(text, sizeof text,
                    "no odometry from PX4 for %.1f s: a TRACKING request would be refused", silent);
      reason = text;
    } else if (out.state == px4::BridgeState::kStreaming && have_status_ && !o_.shadow &&
               nav_state_ != px4::kNavStateOffboard) {
      state = helix::HEALTH_STATE_DEGRADED;
      reason = "streaming, but PX4 is in nav_state " + std::to_string(nav_state_) +
               (armed_ ? "" : ", disarmed") +
               ", not OFFBOARD: its pilot or ground station "
               "switches it (or start the bridge with --switch-to-offboard)";
    } else if (!request_error_.empty() || !plan_error_.empty()) {
      state = helix::HEALTH_STATE_DEGRADED;
      reason = !request_error_.empty() ? request_error_ : plan_error_;
    }
    if (o_.shadow) reason += reason.empty() ? "shadow: nothing sent to PX4" : " (shadow)";
    if (health_.update(state, reason)) {
      std::cout << "health " << static_cast<int>(state) << ": " << reason << std::endl;
    }
  }

  Options o_;
  px4::OffboardBridge bridge_;
  CommandTarget target_;
  hd::Participant participant_;
  hd::HealthReporter health_;
  hd::Reader<msgs::VehicleOdometry_PubSubType> odometry_reader_;
  hd::Reader<msgs::VehicleStatus_PubSubType> status_reader_;
  hd::Reader<msgs::VehicleCommandAck_PubSubType> ack_reader_;
  hd::Writer<msgs::TrajectorySetpoint_PubSubType> setpoint_writer_;
  hd::Writer<msgs::OffboardControlMode_PubSubType> mode_writer_;
  hd::Writer<msgs::VehicleCommand_PubSubType> command_writer_;
  hd::Reader<helix::PlannedTrajectoryPubSubType> plan_reader_;
  hd::Reader<helix::ControlModeRequestPubSubType> request_reader_;
  hd::Writer<helix::StateEstimatePubSubType> estimate_writer_;
  hd::Writer<helix::TrackingStatusPubSubType> status_writer_;
  msgs::VehicleOdometry_ odometry_;
  msgs::TrajectorySetpoint_ setpoint_;
  helix::StateEstimate estimate_;
  helix::TrackingStatus status_;
  std::string plan_error_, request_error_;
  std::uint32_t plan_id_ = helix::NO_ID, request_id_ = helix::NO_ID;
  px4::BridgeState last_state_ = px4::BridgeState::kIdle;
  bool have_odometry_ = false, have_status_ = false, armed_ = false;
  std::chrono::steady_clock::time_point odometry_arrived_{};
  std::uint8_t nav_state_ = 0;
  std::uint64_t setpoints_ = 0, estimates_ = 0;
};

void declare_options(CLI::App& app, Options& o) {
  hd::add_vehicle_service_options(app, o, "Vehicle flown (its plans, requests and estimate)");
  app.add_option("--px4-namespace", o.px4_namespace,
                 "PX4's DDS namespace (uxrce_dds_client start -n NS): topics rt/NS/fmu/...; "
                 "default none: rt/fmu/...");
  app.add_flag("--shadow", o.shadow,
               "Compute and log the setpoints, send nothing to PX4 (a dry run beside a pilot)");
  app.add_flag("--switch-to-offboard", o.switch_to_offboard,
               "On a TRACKING request, after 1 s of setpoints, ask PX4 for offboard mode and "
               "arming (vehicle_command 176 and 400); default: the pilot or ground station does");
  app.add_option("--estimate", o.estimate,
                 "px4: publish PX4's odometry (EKF2) as helix/state_estimate (do not run "
                 "helix-estimator then) | none")
      ->check(CLI::IsMember({"px4", "none"}))
      ->capture_default_str();
  app.add_option("--odometry-timeout", o.odometry_timeout,
                 "s: odometry older than this stops the stream (PX4 sends it at 100 Hz)")
      ->check(CLI::Range(0.02, 5.0))
      ->capture_default_str();
  app.add_option("--target-system", o.target_system, "PX4's MAV_SYS_ID, for vehicle_command")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  app.add_option("--target-component", o.target_component,
                 "PX4's MAVLink component id, for vehicle_command")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
}

int run(Options& o) {
  Px4Bridge bridge(o);
  return bridge.run();
}

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(
      argc, argv, "helix-px4-bridge",
      "helix-px4-bridge: a PX4 vehicle (v1.15, uXRCE-DDS) flying helix's planned trajectories "
      "as offboard setpoints",
      declare_options, run);
}
