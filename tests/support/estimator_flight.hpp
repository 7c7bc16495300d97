// Test support of the estimator tests and benchmarks: the Lynx (HELIX_VEHICLE_DATA_DIR), and a
// flight of the simulator (libcore, in process) over a scenario flown by the test pilot, whose
// sensor samples are recorded once so that several estimators can be fed the same stream.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "estimator/estimator.hpp"
#include "evaluation/sim_feed.hpp"
#include "evaluation/test_pilot.hpp"
#include "sim/simulator.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::estimator::test {

inline const vehicle::VehicleParams& lynx() {
  static const vehicle::VehicleParams p =
      vehicle::load_vehicle_file(std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml");
  return p;
}

// One step of a recorded flight: the truth and the samples released at that step.
struct Step {
  sim::Truth truth;
  sim::SensorFrame frame;  // as the simulator released them
  sim::SensorErrors errors;
  bool imu = false, gnss = false, heading = false, air_data = false;
  ImuSample imu_sample;
  GnssSample gnss_sample;
  HeadingSample heading_sample;
  AirDataSample air_data_sample;
};

struct Recording {
  double step_period = 0.02;
  std::vector<Step> steps;
};

// Flies `scenario` (truncated to `duration` s if > 0) in the simulator configured by `sim`.
inline Recording record_flight(const sim::SimConfig& sim_config, const EstimatorConfig& config,
                               const evaluation::Scenario& scenario, double duration = 0.0) {
  const evaluation::TestPilot pilot(lynx(), scenario, 1.0 / sim_config.control_rate_hz,
                                    sim_config.environment);
  auto simulator = std::make_unique<sim::Simulator>(lynx(), sim_config);
  evaluation::SimFeed feed(sim_config.sensors, config);
  Recording r;
  r.step_period = simulator->step_period();
  const auto keep = [&](const sim::StepOutput& out) {
    Step s;
    s.truth = out.truth;
    s.errors = simulator->sensor_errors();
    s.frame = out.sensors;
    const sim::SensorFrame& f = out.sensors;
    if ((s.imu = f.imu.valid)) s.imu_sample = feed.imu(f.imu);
    if ((s.heading = f.heading.valid)) s.heading_sample = feed.heading(f.heading);
    if ((s.air_data = f.air_data.valid)) s.air_data_sample = feed.air_data(f.air_data);
    if ((s.gnss = f.gnss.valid)) s.gnss_sample = feed.gnss(f.gnss);
    r.steps.push_back(s);
  };
  const sim::StepOutput* out =
      &simulator->reset(pilot.initial_state(), pilot.initial_trim().controls);
  keep(*out);
  const double t_end = duration > 0.0 ? duration : scenario.duration();
  const auto n = static_cast<std::size_t>(std::llround(t_end / r.step_period));
  for (std::size_t k = 0; k < n; ++k) {
    out = &simulator->step(pilot.command(out->time, out->truth));
    if (!out->ok()) break;
    keep(*out);
  }
  return r;
}

// Feeds one step in the lock-step order (IMU, heading, air data, GNSS) and runs the watchdog.
inline void feed(Estimator& e, const Step& s) {
  if (s.imu) e.update(s.imu_sample);
  if (s.heading) e.update(s.heading_sample);
  if (s.air_data) e.update(s.air_data_sample);
  if (s.gnss) e.update(s.gnss_sample);
  e.check(s.truth.time);
}

inline NominalState truth_of(const Step& s) { return evaluation::truth_state(s.truth, s.errors); }

// A short level flight at 20 m/s: legs of the manoeuvring scenario are not needed.
inline evaluation::Scenario level_flight(double duration, double speed = 20.0,
                                         double turn_rate = 0.0) {
  evaluation::Scenario s;
  s.legs = {{speed, 0.0, turn_rate, duration}};
  return s;
}

}  // namespace helix::estimator::test
