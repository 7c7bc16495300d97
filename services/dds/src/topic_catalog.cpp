#include "helix_dds/topic_catalog.hpp"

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

const std::array<TopicInfo, 17> kCatalog{{
    {helix::TOPIC_MOTION_LIBRARY, "helix::MotionLibrary", kDurable, "library_id",
     "helix-library-server", "helix-smoother, helix-controller"},
    {helix::TOPIC_PRIMITIVE_REQUEST, "helix::PrimitiveRequest", kCommand, "library_id",
     "user, helix CLI", "helix-library-server"},
    {helix::TOPIC_PRIMITIVE_REPLY, "helix::PrimitiveReply", kReply, "library_id",
     "helix-library-server", "requester"},
    {helix::TOPIC_PATH_REQUEST, "helix::PathRequest", kCommand, "vehicle_id", "user, mission tool",
     "helix-smoother"},
    {helix::TOPIC_PLANNED_TRAJECTORY, "helix::PlannedTrajectory", kDurable, "vehicle_id",
     "helix-smoother", "helix-controller, any subscriber"},
    {helix::TOPIC_PLAN_REPLY, "helix::PlanReply", kReply, "", "helix-smoother", "requester"},
    {helix::TOPIC_VEHICLE_STATE, "helix::VehicleState", kStream, "vehicle_id", "helix-sim (truth)",
     "logging, tests"},
    {helix::TOPIC_IMU, "helix::ImuSample", kStream, "vehicle_id", "helix-sim | bridge",
     "helix-estimator"},
    {helix::TOPIC_GNSS, "helix::GnssSample", kStream, "vehicle_id", "helix-sim | bridge",
     "helix-estimator"},
    {helix::TOPIC_HEADING, "helix::HeadingSample", kStream, "vehicle_id", "helix-sim | bridge",
     "helix-estimator"},
    {helix::TOPIC_AIR_DATA, "helix::AirDataSample", kStream, "vehicle_id", "helix-sim | bridge",
     "helix-estimator"},
    {helix::TOPIC_STATE_ESTIMATE, "helix::StateEstimate", kStream, "vehicle_id", "helix-estimator",
     "helix-controller"},
    {helix::TOPIC_ACTUATOR_COMMAND, "helix::ActuatorCommand", kStream, "vehicle_id",
     "helix-controller", "helix-sim | bridge"},
    {helix::TOPIC_CONTROL_MODE_REQUEST, "helix::ControlModeRequest", kCommand, "vehicle_id",
     "user, helix CLI", "helix-controller"},
    {helix::TOPIC_TRACKING_STATUS, "helix::TrackingStatus", kStream, "vehicle_id",
     "helix-controller", "monitors, logging"},
    {helix::TOPIC_SIM_CLOCK, "helix::SimClock", kStream, "", "helix-sim", "every service"},
    {helix::TOPIC_HEALTH, "helix::Health", kHealth, "service", "every service", "monitors"},
}};
}  // namespace

std::span<const TopicInfo> topic_catalog() { return kCatalog; }

const TopicInfo& topic_info(std::string_view name) {
  for (const auto& info : topic_catalog()) {
    if (info.name == name) {
      return info;
    }
  }
  throw DdsError("unknown topic '" + std::string(name) + "'");
}

}  // namespace helix::dds
