// libcore sim -> IDL: truth and sensor samples as the vehicle contract (idl/vehicle.idl, sim.idl)
// carries them; the one place where helix-sim and helix-replay fill topic samples.
#pragma once

#include <cstdint>
#include <string>

#include "sim.h"
#include "sim/sim_config.hpp"
#include "sim/simulator.hpp"
#include "vehicle.h"

namespace helix::convert {

// Seconds on the run's time base as a contract Time ({-1, 750000000} = -0.25 s).
helix::Time to_idl_time(double seconds);
double from_idl_time(const helix::Time& t);
// CLOCK_REALTIME now (wall_stamp fields).
helix::Time wall_now();

// A string<64> field value: throws std::invalid_argument naming `what` unless 1..64 characters.
void check_bounded(const std::string& text, const std::string& what);

helix::VehicleState to_idl(const sim::Truth& truth, const std::string& vehicle_id);

// Sensor samples; `sequence` is the writer's per-topic counter. Accuracies (sigma fields) come
// from the sensor configuration; the GNSS fix is placed on WGS-84 flat-earth around `origin`.
helix::ImuSample to_idl(const sim::ImuSample& s, const std::string& vehicle_id,
                        std::uint64_t sequence);
helix::GnssSample to_idl(const sim::GnssSample& s, const std::string& vehicle_id,
                         std::uint64_t sequence, const sim::GnssConfig& config,
                         const helix::GeodeticPoint& origin);
helix::HeadingSample to_idl(const sim::HeadingSample& s, const std::string& vehicle_id,
                            std::uint64_t sequence, const sim::HeadingConfig& config);
helix::AirDataSample to_idl(const sim::AirDataSample& s, const std::string& vehicle_id,
                            std::uint64_t sequence, double temperature_offset);

helix::SimClock to_idl_clock(const sim::StepOutput& out, const std::string& run_id,
                             double step_period, bool lock_step, helix::SimRunState state);

}  // namespace helix::convert
