#include "helix_dds/topic_catalog.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "control.h"
#include "health.h"
#include "helix_dds/errors.hpp"
#include "library.h"
#include "planning.h"
#include "sim.h"
#include "vehicle.h"

namespace helix::dds {

namespace {
constexpr auto kDurable = TopicClass::kDurable;
constexpr auto kStream = TopicClass::kStream;
constexpr auto kCommand = TopicClass::kCommand;
constexpr auto kReply = TopicClass::kReply;
constexpr auto kHealth = TopicClass::kHealth;

// Writers and readers are DDS-Security identities (deploy/security/make-security.sh makes one
// certificate each and its permissions from this table): helix-cli is the operator's tools (CLI,
// recorder, monitor, launch: it reads every topic and sends the requests, never a command to the
// vehicle), helix-observer a third party that may only watch the plan, the flight and health (and
// say it is alive: helix-view runs as it).
constexpr std::string_view kLibrary = "helix-library-server";
const std::array<TopicInfo, 18> kCatalog{{
    {helix::TOPIC_MOTION_LIBRARY, "helix::MotionLibrary", kDurable, "library_id", kLibrary,
     "helix-smoother helix-controller helix-cli"},
    {helix::TOPIC_PRIMITIVE_REQUEST, "helix::PrimitiveRequest", kCommand, "library_id", "helix-cli",
     "helix-library-server helix-cli"},
    {helix::TOPIC_PRIMITIVE_REPLY, "helix::PrimitiveReply", kReply, "library_id", kLibrary,
     "helix-cli"},
    {helix::TOPIC_PATH_REQUEST, "helix::PathRequest", kCommand, "vehicle_id", "helix-cli",
     "helix-smoother helix-cli"},
    {helix::TOPIC_PLANNED_TRAJECTORY, "helix::PlannedTrajectory", kDurable, "vehicle_id",
     "helix-smoother", "helix-controller helix-cli helix-observer"},
    {helix::TOPIC_PLAN_REPLY, "helix::PlanReply", kReply, "", "helix-smoother", "helix-cli"},
    {helix::TOPIC_VEHICLE_STATE, "helix::VehicleState", kStream, "vehicle_id",
     "helix-sim helix-replay", "helix-controller helix-cli helix-observer"},
    {helix::TOPIC_IMU, "helix::ImuSample", kStream, "vehicle_id", "helix-sim helix-replay",
     "helix-estimator helix-cli"},
    {helix::TOPIC_GNSS, "helix::GnssSample", kStream, "vehicle_id", "helix-sim helix-replay",
     "helix-estimator helix-cli"},
    {helix::TOPIC_HEADING, "helix::HeadingSample", kStream, "vehicle_id", "helix-sim helix-replay",
     "helix-estimator helix-cli"},
    {helix::TOPIC_AIR_DATA, "helix::AirDataSample", kStream, "vehicle_id", "helix-sim helix-replay",
     "helix-estimator helix-cli"},
    {helix::TOPIC_STATE_ESTIMATE, "helix::StateEstimate", kStream, "vehicle_id", "helix-estimator",
     "helix-controller helix-cli"},
    {helix::TOPIC_ACTUATOR_COMMAND, "helix::ActuatorCommand", kStream, "vehicle_id",
     "helix-controller", "helix-sim helix-cli"},
    {helix::TOPIC_CONTROL_MODE_REQUEST, "helix::ControlModeRequest", kCommand, "vehicle_id",
     "helix-cli", "helix-controller helix-cli"},
    {helix::TOPIC_TRACKING_STATUS, "helix::TrackingStatus", kStream, "vehicle_id",
     "helix-controller", "helix-cli helix-observer"},
    {helix::TOPIC_SIM_CLOCK, "helix::SimClock", kStream, "", "helix-sim",
     "helix-estimator helix-controller helix-cli"},
    {helix::TOPIC_HEALTH, "helix::Health", kHealth, "service",
     "helix-library-server helix-smoother helix-sim helix-replay helix-estimator helix-controller "
     "helix-cli helix-observer",
     "helix-cli helix-observer"},
    {kPingTopic, "helix::Health", kHealth, "service", "helix-cli", "helix-cli"},
}};
}  // namespace

std::span<const TopicInfo> topic_catalog() { return kCatalog; }

std::vector<std::string> identities_of(std::string_view list) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < list.size()) {
    const std::size_t end = std::min(list.find(' ', at), list.size());
    if (end > at) out.emplace_back(list.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

const TopicInfo& topic_info(std::string_view name) {
  for (const auto& info : topic_catalog()) {
    if (info.name == name) {
      return info;
    }
  }
  throw DdsError("unknown topic '" + std::string(name) + "'");
}

}  // namespace helix::dds
