// The vehicle's side of the contract, as helix-sim and helix-replay both publish it (and a bridge
// to a real vehicle would): the truth and the four sensor topics (idl/vehicle.idl).
#pragma once

#include "helix_dds/endpoints.hpp"
#include "helix_dds/participant.hpp"
#include "vehiclePubSubTypes.h"

namespace helix::services {

struct VehicleWriters {
  explicit VehicleWriters(dds::Participant& participant)
      : state(participant, helix::TOPIC_VEHICLE_STATE),
        imu(participant, helix::TOPIC_IMU),
        gnss(participant, helix::TOPIC_GNSS),
        heading(participant, helix::TOPIC_HEADING),
        air_data(participant, helix::TOPIC_AIR_DATA) {}

  dds::Writer<helix::VehicleStatePubSubType> state;
  dds::Writer<helix::ImuSamplePubSubType> imu;
  dds::Writer<helix::GnssSamplePubSubType> gnss;
  dds::Writer<helix::HeadingSamplePubSubType> heading;
  dds::Writer<helix::AirDataSamplePubSubType> air_data;
};

}  // namespace helix::services
