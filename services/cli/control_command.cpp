// `helix control engage|hold|track|disengage|failsafe --vehicle-id V`: one ControlModeRequest to
// helix-controller, answered when its TrackingStatus echoes the request id (mode_request_id);
// prints the mode that results and, for a refusal, the reason the controller's health gives.
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "common_convert.hpp"
#include "controlPubSubTypes.h"
#include "enum_names.hpp"
#include "healthPubSubTypes.h"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/wall_clock.hpp"

namespace helix::cli {

namespace {

namespace hd = helix::dds;
using Clock = std::chrono::steady_clock;

struct ControlOptions {
  hd::DdsCliOptions dds;
  std::string vehicle_id;
  std::uint32_t trim_id = 0;             // NO_ID: the controller's default
  std::uint32_t trajectory_request = 0;  // NO_ID: the plan held
  double timeout = 5.0;                  // s
  double until_complete = 0.0;           // track: s to wait for trajectory_complete (0: don't)
};

// After TRACKING was accepted: waits until the tracking status says the plan is complete
// (success) or the controller is in FAILSAFE (failure), at most `seconds`.
void wait_complete(hd::Reader<helix::TrackingStatusPubSubType>& reader, const std::string& vehicle,
                   double seconds) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1e3));
  helix::TrackingStatus status;
  while (Clock::now() < deadline) {
    if (!reader.take(status, std::chrono::milliseconds(50)) ||
        status.vehicle_id().to_string() != vehicle) {
      continue;
    }
    if (status.control_mode() == helix::CONTROL_MODE_FAILSAFE) {
      throw CliError("FAILSAFE at sim step " + std::to_string(status.sim_step()) +
                     " before the plan was complete");
    }
    if (status.trajectory_complete()) {
      std::cout << "plan complete at sim step " << status.sim_step() << '\n';
      return;
    }
  }
  throw CliError("the plan was not complete within " + std::to_string(seconds) + " s");
}

// A request id no earlier invocation used: the wall clock in ms (never NO_ID).
std::uint32_t fresh_request_id() {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  const auto id = static_cast<std::uint32_t>(ms % 4000000000LL);
  return id == helix::NO_ID ? 1 : id;
}

void run_request(const ControlOptions& o, helix::ControlMode wanted) {
  if (!(o.timeout > 0.0) || o.timeout > 3600.0) throw CliError("--timeout must be in (0, 3600] s");
  convert::check_bounded(o.vehicle_id, "--vehicle-id");
  const auto timeout = std::chrono::milliseconds(static_cast<long>(o.timeout * 1000.0));
  // What flies the vehicle: helix-controller, or helix-px4-bridge for a PX4 vehicle.
  const auto flies_it = [&o](const std::string& service) {
    return service == "helix-controller/" + o.vehicle_id ||
           service == "helix-px4-bridge/" + o.vehicle_id;
  };
  hd::Participant participant(hd::participant_options(o.dds, "helix-cli/control"));
  hd::Writer<helix::ControlModeRequestPubSubType> writer(participant,
                                                         helix::TOPIC_CONTROL_MODE_REQUEST);
  hd::Reader<helix::TrackingStatusPubSubType> status_reader(participant,
                                                            helix::TOPIC_TRACKING_STATUS);
  hd::Reader<helix::HealthPubSubType> health_reader(participant, helix::TOPIC_HEALTH);
  // The controller is the only writer of tracking status: wait for it too (another reader of
  // mode requests, e.g. a recorder, may be the one matched first).
  if (!writer.wait_for_matched(1, timeout) || !status_reader.wait_for_matched(1, timeout)) {
    throw CliError("no helix-controller (or helix-px4-bridge) listening on domain " +
                   std::to_string(participant.domain_id()) + " within " +
                   std::to_string(o.timeout) + " s");
  }
  helix::ControlModeRequest r;
  r.schema_version(helix::SCHEMA_VERSION);
  r.vehicle_id(o.vehicle_id);
  r.requester("helix-control/" + std::to_string(getpid()));
  r.request_id(fresh_request_id());
  r.stamp(hd::wall_clock_now());
  r.control_mode(wanted);
  r.trim_id(o.trim_id);
  r.trajectory_request_id(o.trajectory_request);
  writer.write(r);

  const auto deadline = Clock::now() + timeout;
  std::string health_reason;
  helix::Health health;
  helix::TrackingStatus status;
  while (Clock::now() < deadline) {
    while (health_reader.take(health)) {
      if (flies_it(health.service().to_string())) health_reason = health.last_error();
    }
    if (!status_reader.take(status, std::chrono::milliseconds(20)) ||
        status.vehicle_id().to_string() != o.vehicle_id ||
        status.mode_request_id() != r.request_id()) {
      continue;
    }
    if (status.control_mode() == wanted ||
        (wanted == helix::CONTROL_MODE_TRACKING && status.trajectory_complete() &&
         status.control_mode() == helix::CONTROL_MODE_TRIM_HOLD)) {
      std::cout << "request " << r.request_id() << ": mode "
                << helix::convert::control_mode_name(status.control_mode())
                << (wanted != status.control_mode() ? " (plan complete: the arrival trim held)"
                                                    : "")
                << '\n';
      if (wanted == helix::CONTROL_MODE_TRACKING && o.until_complete > 0.0) {
        wait_complete(status_reader, o.vehicle_id, o.until_complete);
      }
      return;
    }
    // Refused: the controller puts the reason on its health at once.
    const std::string tag = "request " + std::to_string(r.request_id()) + " ";
    const auto reason_deadline = std::min(deadline, Clock::now() + std::chrono::seconds(2));
    while (health_reason.rfind(tag, 0) != 0 && Clock::now() < reason_deadline) {
      if (health_reader.take(health, std::chrono::milliseconds(50)) &&
          flies_it(health.service().to_string())) {
        health_reason = health.last_error();
      }
    }
    throw CliError(std::string("mode ") + helix::convert::control_mode_name(status.control_mode()) +
                   ", not " + helix::convert::control_mode_name(wanted) + ": " +
                   (health_reason.rfind(tag, 0) == 0 ? health_reason : "no reason given"));
  }
  throw CliError("no tracking status of '" + o.vehicle_id + "' echoed request " +
                 std::to_string(r.request_id()) + " within " + std::to_string(o.timeout) + " s");
}

}  // namespace

void add_control_command(CLI::App& app) {
  auto* control = app.add_subcommand(
      "control", "Mode requests to helix-controller (the reply is read from its tracking status)");
  control->require_subcommand(1);
  auto o = std::make_shared<ControlOptions>();
  const std::map<std::string, std::pair<helix::ControlMode, const char*>> verbs = {
      {"engage",
       {helix::CONTROL_MODE_TRIM_HOLD,
        "Engage: hold a trim (--trim, default the level "
        "trim nearest the current speed)"}},
      {"hold", {helix::CONTROL_MODE_TRIM_HOLD, "Hold a trim with its LQR (--trim)"}},
      {"track", {helix::CONTROL_MODE_TRACKING, "Track the ACCEPTED plan held"}},
      {"disengage", {helix::CONTROL_MODE_IDLE, "Back to IDLE (the vehicle holds its controls)"}},
      {"failsafe",
       {helix::CONTROL_MODE_FAILSAFE, "Enter the failsafe (hold --trim or the default)"}},
  };
  auto* wait = control->add_subcommand(
      "wait", "Wait until the plan tracked is complete (exit 1 on FAILSAFE or at the timeout)");
  hd::add_dds_options(*wait, o->dds);
  wait->add_option("--vehicle-id", o->vehicle_id, "Vehicle whose controller is watched")
      ->required();
  wait->add_option("--timeout", o->timeout, "Seconds to wait")->capture_default_str();
  wait->callback([o] {
    hd::Participant participant(hd::participant_options(o->dds, "helix-cli/control"));
    hd::Reader<helix::TrackingStatusPubSubType> status(participant, helix::TOPIC_TRACKING_STATUS);
    wait_complete(status, o->vehicle_id, o->timeout);
  });
  for (const auto& [verb, what] : verbs) {
    auto* sub = control->add_subcommand(verb, what.second);
    hd::add_dds_options(*sub, o->dds);
    sub->add_option("--vehicle-id", o->vehicle_id, "Vehicle whose controller is addressed")
        ->required();
    sub->add_option("--trim", o->trim_id, "Library trim id (TRIM_HOLD, FAILSAFE)");
    sub->add_option("--trajectory", o->trajectory_request,
                    "TRACKING: request_id of the plan to track (default: the one held)");
    sub->add_option("--timeout", o->timeout, "Seconds to wait for the echo")->capture_default_str();
    if (verb == "track") {
      sub->add_option("--until-complete", o->until_complete,
                      "Then wait this many seconds for the plan to be complete (FAILSAFE: exit 1)");
    }
    const helix::ControlMode mode = what.first;
    sub->callback([o, mode] { run_request(*o, mode); });
  }
}

}  // namespace helix::cli
