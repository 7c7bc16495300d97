// Sensor faults injected in the simulator: a 50 m GNSS outlier is rejected by the gate; a
// persistent 30 m GNSS offset (a real change of reference) is accepted by the reset rule after
// gnss.reset_after; a 10 s GNSS outage is flown on dead reckoning, DEGRADED, without a jump
// beyond 3 sigma at re-acquisition.
#include <gtest/gtest.h>

#include <cmath>

#include "estimator_flight.hpp"
#include "evaluation/monte_carlo.hpp"

namespace helix::estimator {
namespace {

TEST(Faults, GnssOutlierIsRejected) {
  sim::SimConfig sim_config;
  sim_config.sensors.faults.gnss_jump_time = 30.0;
  sim_config.sensors.faults.gnss_jump = Vec3(50.0, 0.0, 0.0);
  const EstimatorConfig config;
  const test::Recording rec =
      test::record_flight(sim_config, config, evaluation::manoeuvring_scenario(), 40.0);
  Estimator e(config);
  double worst = 0.0;
  bool seen = false;
  for (const test::Step& s : rec.steps) {
    test::feed(e, s);
    if (s.gnss && s.gnss_sample.header.stamp == 30.0) {
      seen = true;
      const Innovation& last = e.counters(Measurement::kGnssPosition).last;
      EXPECT_FALSE(last.accepted);
      EXPECT_NEAR(last.innovation[0], 50.0, 5.0);
      std::printf("[ measured ] 50 m outlier: test ratio %.0f (> 1 rejects)\n", last.test_ratio);
    }
    if (e.initialised() && s.truth.time > 5.0) {
      worst = std::max(worst, (e.estimate().state.r_ned - s.truth.state.r_ned).head<2>().norm());
    }
  }
  ASSERT_TRUE(seen);
  EXPECT_EQ(e.counters(Measurement::kGnssPosition).gated, 1u);
  EXPECT_EQ(e.counters(Measurement::kGnssPosition).resets, 0u);
  EXPECT_LT(worst, 2.0);  // horizontal, after the first 5 s
  EXPECT_EQ(e.status().status, Status::kOk);
}

TEST(Faults, PersistentGnssOffsetIsAcceptedByTheResetRule) {
  sim::SimConfig sim_config;
  sim_config.sensors.faults.gnss_offset_time = 30.0;
  sim_config.sensors.faults.gnss_offset = Vec3(30.0, -20.0, 0.0);
  const EstimatorConfig config;
  const test::Recording rec =
      test::record_flight(sim_config, config, evaluation::manoeuvring_scenario(), 45.0);
  Estimator e(config);
  double reset_at = -1.0;
  for (const test::Step& s : rec.steps) {
    test::feed(e, s);
    if (reset_at < 0 && e.counters(Measurement::kGnssPosition).resets > 0) {
      reset_at = e.counters(Measurement::kGnssPosition).last.stamp;
      const Vec3 offset = e.estimate().state.r_ned - s.truth.state.r_ned;
      std::printf(
          "[ measured ] 30/-20 m GNSS offset from 30 s: reset with the fix of %.1f s, "
          "estimate - truth then (%.1f, %.1f, %.1f) m\n",
          reset_at, offset.x(), offset.y(), offset.z());
      EXPECT_NEAR(offset.x(), 30.0, 5.0);
      EXPECT_NEAR(offset.y(), -20.0, 5.0);
    }
  }
  // Fixes from 30.0 s on are rejected; the one stamped 30.0 + reset_after resets.
  EXPECT_NEAR(reset_at, 30.0 + config.gnss.reset_after, 1e-9);
  EXPECT_EQ(e.counters(Measurement::kGnssPosition).resets, 1u);
  EXPECT_EQ(e.counters(Measurement::kGnssPosition).gated,
            static_cast<std::uint64_t>(config.gnss.reset_after / 0.2 + 0.5));
  EXPECT_EQ(e.status().status, Status::kOk) << e.status().reason.data();
  // Afterwards the new reference is followed: the last fixes are accepted.
  EXPECT_TRUE(e.counters(Measurement::kGnssPosition).last.accepted);
}

TEST(Faults, GnssOutageIsFlownOnDeadReckoning) {
  evaluation::EvaluationOptions o;
  o.runs = 5;
  o.seed = 21;
  o.trace_run = -1;
  o.sim.sensors.faults.gnss_outage_start = 60.0;
  o.sim.sensors.faults.gnss_outage_duration = 10.0;
  const evaluation::EvaluationResult r = evaluation::evaluate(test::lynx(), o);
  const evaluation::OutageFigure& f = r.outage;
  ASSERT_TRUE(f.present);
  std::printf(
      "[ measured ] 10 s GNSS outage, 5 runs: horizontal error at re-acquisition RMS %.2f m "
      "(max %.2f, sigma %.2f), full NEES in the outage %.1f, largest jump %.2f sigma\n",
      f.horizontal_error_end_rms, f.horizontal_error_end_max, f.horizontal_sigma_end, f.nees_mean,
      f.max_jump_sigma);
  EXPECT_TRUE(f.degraded_during);
  EXPECT_LT(f.max_jump_sigma, 3.0);
  EXPECT_LT(f.horizontal_error_end_max, 3.0 * f.horizontal_sigma_end + 0.5);
  EXPECT_EQ(r.runs_ok, 5);
  for (const auto& run : r.per_run) EXPECT_EQ(run.final_status, Status::kOk);
}

}  // namespace
}  // namespace helix::estimator
