// helix-view: a live view of a flight in the browser (docs/view.md). It watches the contract's
// topics as the helix-observer identity (it may read the plan, the flight, the tracking status
// and health, and command nothing), keeps the picture in a ViewModel and serves a page that
// draws it: the planned trajectory in 3-D with its way-points, the flown path, the vehicle's
// attitude, the active primitive, the load factor flown against the plan's, the tracking errors
// and every service's health. The page and three.js are served from this host (no internet);
// the data go to the page as server-sent events.
#include <chrono>
#include <iostream>
#include <string>

#include "controlPubSubTypes.h"
#include "event_stream.hpp"
#include "healthPubSubTypes.h"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/qos_profiles.hpp"
#include "helix_dds/service_main.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/topic_catalog.hpp"
#include "helix_dds/topic_tap.hpp"
#include "planningPubSubTypes.h"
#include "vehiclePubSubTypes.h"
#include "view_model.hpp"
#include "web_server.hpp"

namespace {

namespace hd = helix::dds;
namespace hv = helix::view;

struct Options {
  hd::DdsCliOptions dds;
  std::string vehicle_id;  // empty: the first vehicle seen
  std::string bind = "127.0.0.1";
  int port = 8088;
  std::string web = HELIX_VIEW_WEB_DIR;
  double period = 0.05;  // s between the page's updates
};

// The topic's reader QoS with the recorder's deep history: a replay many times faster than real
// time (or a loaded host) does not drop the states between two turns of the loop.
eprosima::fastdds::dds::DataReaderQos deep_qos(hd::Participant& participant,
                                               const std::string& topic) {
  auto qos = participant.reader_qos(hd::reader_profile(hd::topic_info(topic).topic_class));
  hd::deepen_history(qos);
  return qos;
}

int run(Options& options) {
  if (options.dds.identity.empty()) options.dds.identity = "helix-observer";
  hd::Participant participant(hd::participant_options(options.dds, "helix-view"));
  hd::HealthReporter health(participant, "helix-view", options.vehicle_id);
  hd::Reader<helix::PlannedTrajectoryPubSubType> plans(
      participant, helix::TOPIC_PLANNED_TRAJECTORY,
      deep_qos(participant, helix::TOPIC_PLANNED_TRAJECTORY));
  hd::Reader<helix::VehicleStatePubSubType> states(
      participant, helix::TOPIC_VEHICLE_STATE, deep_qos(participant, helix::TOPIC_VEHICLE_STATE));
  hd::Reader<helix::TrackingStatusPubSubType> statuses(
      participant, helix::TOPIC_TRACKING_STATUS,
      deep_qos(participant, helix::TOPIC_TRACKING_STATUS));
  hd::Reader<helix::HealthPubSubType> heartbeats(participant, helix::TOPIC_HEALTH,
                                                 deep_qos(participant, helix::TOPIC_HEALTH));

  hv::ViewModel model(options.vehicle_id);
  hv::EventStream stream;
  hv::WebServer server(stream, options.web);
  const int port = server.start(options.bind, options.port);
  health.set_state(helix::HEALTH_STATE_OK);
  std::cout << "helix-view on domain " << participant.domain_id() << ": http://" << options.bind
            << ":" << port << "/" << std::endl;

  helix::PlannedTrajectory plan;
  helix::VehicleState state;
  helix::TrackingStatus status;
  helix::Health heartbeat;
  const auto period = std::chrono::duration<double>(options.period);
  auto last_publish = std::chrono::steady_clock::now();
  while (!hd::wait_for_shutdown(std::chrono::milliseconds(5))) {
    while (plans.take(plan)) model.take(plan);
    while (states.take(state)) model.take(state);
    while (statuses.take(status)) model.take(status);
    while (heartbeats.take(heartbeat)) model.take(heartbeat);
    if (std::chrono::steady_clock::now() - last_publish >= period) {
      stream.publish([&] { return model.updates(); }, [&] { return model.snapshot(); });
      last_publish = std::chrono::steady_clock::now();
    }
  }
  health.set_state(helix::HEALTH_STATE_STOPPING);
  server.stop();
  return 0;
}

void declare_options(CLI::App& app, Options& options) {
  hd::add_dds_options(app, options.dds);
  app.add_option("--vehicle-id", options.vehicle_id,
                 "Vehicle shown (default: the first one a plan or a state names)");
  app.add_option("--bind", options.bind,
                 "Address the page is served on (default 127.0.0.1: this host only)");
  app.add_option("--port", options.port, "TCP port of the page; 0 = any free one")
      ->check(CLI::Range(0, 65535));
  app.add_option("--web", options.web, "Folder of the page (default: the source tree's)");
  app.add_option("--period", options.period, "Seconds between the page's updates")
      ->check(CLI::Range(0.01, 10.0));
}

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(argc, argv, "helix-view",
                                   "Live view of a flight in the browser: plan, flown path, "
                                   "attitude, load factor, tracking errors, health",
                                   declare_options, run);
}
