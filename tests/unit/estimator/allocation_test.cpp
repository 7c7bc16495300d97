// update() and check() allocate nothing: a counting global operator new around every call of a
// flight with retrodiction, pending measurements, gating, the reset rule, bad input, an IMU gap
// and re-initialisation.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "allocation_counter.hpp"
#include "estimator_flight.hpp"

namespace helix::estimator {
namespace {

TEST(EstimatorAllocations, UpdateAndCheckAllocateNothing) {
  sim::SimConfig sim_config;
  sim_config.sensors.faults.gnss_jump_time = 12.0;
  sim_config.sensors.faults.gnss_jump = Vec3(60.0, 0.0, 0.0);
  sim_config.sensors.faults.gnss_offset_time = 20.0;
  sim_config.sensors.faults.gnss_offset = Vec3(0.0, 40.0, 0.0);
  sim_config.sensors.faults.imu_freeze_start = 35.0;
  sim_config.sensors.faults.imu_freeze_duration = 0.5;
  const EstimatorConfig config;
  const test::Recording rec =
      test::record_flight(sim_config, config, evaluation::manoeuvring_scenario(), 45.0);
  Estimator e(config);
  const long before = helix::test::allocation_count();
  for (std::size_t k = 0; k < rec.steps.size(); ++k) {
    const test::Step& s = rec.steps[k];
    if (k % 97 == 0 && s.imu && s.heading) {
      e.update(s.heading_sample);  // ahead of its IMU sample: waits (pending)
      e.update(s.imu_sample);
      if (s.air_data) e.update(s.air_data_sample);
      if (s.gnss) e.update(s.gnss_sample);
    } else {
      test::feed(e, s);
    }
    if (k == 400) {
      ImuSample bad = s.imu_sample;
      bad.omega_body.x() = std::numeric_limits<double>::quiet_NaN();
      e.update(bad);
      std::strcpy(bad.header.vehicle_id.data(), "someone-else");
      e.update(bad);
    }
    e.check(s.truth.time + 0.1);
  }
  const long after = helix::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(e.counters(Measurement::kGnssPosition).gated, 5u);
  EXPECT_EQ(e.counters(Measurement::kGnssPosition).resets, 1u);
  EXPECT_GT(e.counters(Stream::kImu).rejected[static_cast<int>(Rejection::kFrozen)], 5u);
  EXPECT_TRUE(e.initialised());
  auto* probe = new int(3);  // the counter works
  EXPECT_EQ(helix::test::allocation_count(), after + 1);
  delete probe;
}

}  // namespace
}  // namespace helix::estimator
