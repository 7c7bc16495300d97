// The generated PubSubType of every type of the topic catalog (topic_catalog.cpp), by its
// registered name: what the code that handles every topic without knowing the types (the
// recorder's taps, the replay's writers) dispatches on.
#pragma once

#include <string_view>

#include "controlPubSubTypes.h"
#include "healthPubSubTypes.h"
#include "libraryPubSubTypes.h"
#include "planningPubSubTypes.h"
#include "simPubSubTypes.h"
#include "vehiclePubSubTypes.h"

namespace helix::dds {

namespace detail {
template <class PubSubType>
struct TypeTag {
  using type = PubSubType;
};
}  // namespace detail

// Calls visit(detail::TypeTag<PubSubType>{}) for the PubSubType registered as `type` and returns
// true; false when no catalog type has that name.
template <class Visit>
bool visit_catalog_type(std::string_view type, Visit&& visit) {
  auto is = [&]<class PubSubType>(std::string_view name, detail::TypeTag<PubSubType> tag) {
    if (type != name) return false;
    visit(tag);
    return true;
  };
  using detail::TypeTag;
  return is("helix::MotionLibrary", TypeTag<helix::MotionLibraryPubSubType>{}) ||
         is("helix::PrimitiveRequest", TypeTag<helix::PrimitiveRequestPubSubType>{}) ||
         is("helix::PrimitiveReply", TypeTag<helix::PrimitiveReplyPubSubType>{}) ||
         is("helix::PathRequest", TypeTag<helix::PathRequestPubSubType>{}) ||
         is("helix::PlannedTrajectory", TypeTag<helix::PlannedTrajectoryPubSubType>{}) ||
         is("helix::PlanReply", TypeTag<helix::PlanReplyPubSubType>{}) ||
         is("helix::VehicleState", TypeTag<helix::VehicleStatePubSubType>{}) ||
         is("helix::ImuSample", TypeTag<helix::ImuSamplePubSubType>{}) ||
         is("helix::GnssSample", TypeTag<helix::GnssSamplePubSubType>{}) ||
         is("helix::HeadingSample", TypeTag<helix::HeadingSamplePubSubType>{}) ||
         is("helix::AirDataSample", TypeTag<helix::AirDataSamplePubSubType>{}) ||
         is("helix::StateEstimate", TypeTag<helix::StateEstimatePubSubType>{}) ||
         is("helix::ActuatorCommand", TypeTag<helix::ActuatorCommandPubSubType>{}) ||
         is("helix::ControlModeRequest", TypeTag<helix::ControlModeRequestPubSubType>{}) ||
         is("helix::TrackingStatus", TypeTag<helix::TrackingStatusPubSubType>{}) ||
         is("helix::SimClock", TypeTag<helix::SimClockPubSubType>{}) ||
         is("helix::Health", TypeTag<helix::HealthPubSubType>{});
}

}  // namespace helix::dds
