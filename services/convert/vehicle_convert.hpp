// The vehicle contract (idl/vehicle.idl) <-> libcore/sim: the truth as VehicleState and the
// sensor samples, the one place where helix-sim and helix-replay fill (and the estimator will
// read) these topics. Fields the IDL carries beyond libcore are derived here: the attitude
// quaternion, the GNSS fix on WGS-84, the sensors' accuracies from their configuration, the ISA
// static pressure and temperature.
#pragma once

#include <cstdint>
#include <string>

#include "sim/sensors.hpp"
#include "sim/truth.hpp"
#include "vehicle.h"

namespace helix::convert {

helix::VehicleState to_idl(const sim::Truth& truth, const std::string& vehicle_id);
// The truth a VehicleState carries; air_velocity_body = v_body - alpha^T wind_ned and the
// airspeed are derived (VehicleState has neither).
sim::Truth from_idl(const helix::VehicleState& state);

// Sensor samples; `sequence` is the writer's per-topic counter. Accuracies (sigma fields) come
// from the sensor configuration; the GNSS fix is placed on WGS-84 flat-earth around `origin`.
helix::ImuSample to_idl(const sim::ImuSample& s, const std::string& vehicle_id,
                        std::uint64_t sequence);
helix::GnssSample to_idl(const sim::GnssSample& s, const std::string& vehicle_id,
                         std::uint64_t sequence, const sim::GnssConfig& config,
                         const helix::GeodeticPoint& origin);
helix::HeadingSample to_idl(const sim::HeadingSample& s, const std::string& vehicle_id,
                            std::uint64_t sequence, const sim::HeadingConfig& config);
// Static pressure and temperature of the ISA (offset by `temperature_offset`, K) at the
// measured pressure altitude.
helix::AirDataSample to_idl(const sim::AirDataSample& s, const std::string& vehicle_id,
                            std::uint64_t sequence, double temperature_offset);

// The measurements a sample carries. `valid` (a sample was released) is true, except for a GNSS
// sample without a fix and a heading sample without a heading; an air-data sample whose airspeed
// is not valid reads NaN for it (the baro altitude always is).
sim::ImuSample from_idl(const helix::ImuSample& s);
sim::GnssSample from_idl(const helix::GnssSample& s);
sim::HeadingSample from_idl(const helix::HeadingSample& s);
sim::AirDataSample from_idl(const helix::AirDataSample& s);

}  // namespace helix::convert
