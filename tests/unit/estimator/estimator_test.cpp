// The estimator on the simulator's samples: with noise off and biases zero it follows the truth
// to round-off; its state machine (INITIALISING -> OK -> DEGRADED -> OK, FAILED on a silent or
// frozen IMU); delayed fusion against fusion on arrival on the same flight.
#include <gtest/gtest.h>

#include <cmath>

#include "estimator_flight.hpp"
#include "evaluation/monte_carlo.hpp"
#include "sim/sim_config.hpp"

namespace helix::estimator {
namespace {

using test::feed;
using test::Recording;

// The ideal environment (no noise, bias, delay, turbulence; every sensor at the control rate),
// truth integrated by RK4 at 16 substeps (its own error ~1e-13 m over the run).
sim::SimConfig ideal_sim() {
  sim::SimConfig c = sim::ideal_config();
  c.integrator.method = sim::IntegratorMethod::kRk4;
  c.integrator.rk4_substeps = 16;
  return c;
}

EstimatorConfig ideal_estimator() {
  EstimatorConfig c;
  c.imu.frozen_samples = 0;  // a trim's noiseless samples repeat exactly
  return c;
}

TEST(Estimator, NoiseOffFollowsTheTruthToRoundOff) {
  const EstimatorConfig config = ideal_estimator();
  double worst_r = 0.0, worst_v = 0.0, worst_att = 0.0, worst_bias = 0.0;
  for (double turn_rate : {0.0, 0.1}) {
    const Recording rec =
        test::record_flight(ideal_sim(), config, test::level_flight(60.0, 20.0, turn_rate));
    ASSERT_EQ(rec.steps.size(), 3001u);
    Estimator estimator(config);
    int checked = 0;
    for (const test::Step& s : rec.steps) {
      feed(estimator, s);
      if (!estimator.initialised()) continue;
      ASSERT_EQ(estimator.status().status, Status::kOk) << estimator.status().reason.data();
      const StateVector e = difference(test::truth_of(s), estimator.estimate().state);
      worst_r = std::max(worst_r, e.segment<3>(kPosition).cwiseAbs().maxCoeff());
      worst_v = std::max(worst_v, e.segment<3>(kVelocity).cwiseAbs().maxCoeff());
      worst_att = std::max(worst_att, e.segment<3>(kAttitude).cwiseAbs().maxCoeff());
      worst_bias = std::max(worst_bias, e.segment<6>(kGyroBias).cwiseAbs().maxCoeff());
      ++checked;
    }
    EXPECT_EQ(checked, 3001) << "initialised on the first samples";
  }
  std::printf(
      "[ measured ] noise off, 60 s level and turning at 20 m/s: max error position %.2e "
      "m, velocity %.2e m/s, attitude %.2e rad, IMU biases %.2e\n",
      worst_r, worst_v, worst_att, worst_bias);
  EXPECT_LT(worst_r, 1e-8);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_att, 1e-11);
  EXPECT_LT(worst_bias, 1e-11);
}

TEST(Estimator, StateMachineInitialisesAndDegradesWithoutGnss) {
  sim::SimConfig sim_config;  // deploy/sim/default.yaml
  sim_config.sensors.faults.gnss_outage_start = 10.0;
  sim_config.sensors.faults.gnss_outage_duration = 5.0;
  const EstimatorConfig config;
  const Recording rec = test::record_flight(sim_config, config, test::level_flight(25.0));
  Estimator estimator(config);
  EXPECT_EQ(estimator.status().status, Status::kInitialising);
  EXPECT_STREQ(estimator.status().reason.data(), "waiting for IMU samples");
  double ok_at = -1.0, degraded_at = -1.0, recovered_at = -1.0;
  for (const test::Step& s : rec.steps) {
    feed(estimator, s);
    const Status st = estimator.status().status;
    const double t = s.truth.time;
    if (ok_at < 0 && st == Status::kOk) ok_at = t;
    if (degraded_at < 0 && st == Status::kDegraded) {
      degraded_at = t;
      EXPECT_NE(std::string(estimator.status().reason.data()).find("dead reckoning"),
                std::string::npos);
    }
    if (degraded_at > 0 && recovered_at < 0 && st == Status::kOk) recovered_at = t;
    if (t < 0.1) {
      EXPECT_EQ(st, Status::kInitialising);
    }
  }
  // The first fix (stamped 0) arrives at 0.1 s; the last fix before the outage is stamped
  // 9.8 s, so DEGRADED when nothing is fused for more than gnss.timeout = 1 s; OK again at the
  // first fix after 15 s, which arrives 0.1 s late.
  EXPECT_NEAR(ok_at, 0.1, 1e-9);
  EXPECT_NEAR(degraded_at, 9.8 + 1.0 + 0.02, 0.021);
  EXPECT_NEAR(recovered_at, 15.1, 1e-9);
}

TEST(Estimator, SilentImuIsFailedWithinTwoPeriodsAndRecovers) {
  const EstimatorConfig config;
  const Recording rec = test::record_flight(sim::SimConfig{}, config, test::level_flight(6.0));
  Estimator estimator(config);
  double failed_at = -1.0, last_imu = 0.0, ok_again = -1.0;
  for (const test::Step& s : rec.steps) {
    const double t = s.truth.time;
    test::Step cut = s;
    cut.imu = s.imu && !(t > 2.0 && t < 3.0);  // the IMU stream stops for 1 s
    if (cut.imu) last_imu = t;
    feed(estimator, cut);
    if (failed_at < 0 && estimator.status().status == Status::kFailed) {
      failed_at = t;
      EXPECT_NE(std::string(estimator.status().reason.data()).find("IMU stale"), std::string::npos)
          << estimator.status().reason.data();
      EXPECT_NEAR(t - last_imu, 0.04, 1e-9) << "two IMU periods";
    }
    if (failed_at > 0 && ok_again < 0 && estimator.status().status == Status::kOk) ok_again = t;
  }
  EXPECT_GT(failed_at, 2.0);
  // Re-initialised from the first fix taken after the IMU came back (fixes every 0.2 s, 0.1 s
  // late).
  EXPECT_GT(ok_again, 3.0);
  EXPECT_LT(ok_again, 3.35);
}

TEST(Estimator, FrozenImuIsFailedWithinTwoPeriods) {
  sim::SimConfig sim_config;
  sim_config.sensors.faults.imu_freeze_start = 5.0;
  sim_config.sensors.faults.imu_freeze_duration = 1.0;
  const EstimatorConfig config;
  const Recording rec = test::record_flight(sim_config, config, test::level_flight(8.0));
  Estimator estimator(config);
  double failed_at = -1.0, ok_again = -1.0;
  for (const test::Step& s : rec.steps) {
    feed(estimator, s);
    if (failed_at < 0 && estimator.status().status == Status::kFailed) {
      failed_at = s.truth.time;
      EXPECT_NE(std::string(estimator.status().reason.data()).find("IMU frozen"),
                std::string::npos);
    }
    if (failed_at > 0 && ok_again < 0 && estimator.status().status == Status::kOk) {
      ok_again = s.truth.time;
    }
  }
  // The sample at 5.0 s repeats the one at 4.98 s, and so does the one at 5.02 s: FAILED there,
  // two periods after the last good sample.
  EXPECT_NEAR(failed_at, 5.02, 1e-9);
  EXPECT_GT(estimator.counters(Stream::kImu).rejected[static_cast<int>(Rejection::kFrozen)], 40u);
  EXPECT_GT(ok_again, 6.0);
  EXPECT_LT(ok_again, 6.35);
}

// Same flights, same seeds: the stamp-aware fusion against fusing each sample when it arrives
// (GNSS 0.1 s, air data 0.02 s late).
TEST(Estimator, DelayedFusionBeatsFusionOnArrival) {
  evaluation::EvaluationOptions o;
  o.runs = 3;
  o.seed = 11;
  o.trace_run = -1;
  const evaluation::EvaluationResult delayed = evaluation::evaluate(test::lynx(), o);
  o.estimator.delayed_fusion = false;
  const evaluation::EvaluationResult arrival = evaluation::evaluate(test::lynx(), o);
  const auto rms = [](const evaluation::EvaluationResult& r, const std::string& name) {
    for (const auto& e : r.errors) {
      if (e.name == name) return e.rms;
    }
    return -1.0;
  };
  const double h_d = rms(delayed, "position horizontal"), h_a = rms(arrival, "position horizontal");
  const double v_d = rms(delayed, "velocity north"), v_a = rms(arrival, "velocity north");
  std::printf(
      "[ measured ] 3 runs, delayed fusion vs on arrival: horizontal position RMS %.3f vs "
      "%.3f m, north velocity RMS %.4f vs %.4f m/s, full NEES %.1f vs %.1f, GNSS "
      "position NIS %.2f vs %.2f\n",
      h_d, h_a, v_d, v_a, delayed.nees[0].mean, arrival.nees[0].mean, delayed.nis[0].mean,
      arrival.nis[0].mean);
  EXPECT_LT(h_d, 0.5 * h_a);
  EXPECT_LT(v_d, 0.5 * v_a);
  EXPECT_LT(delayed.nees[0].mean, arrival.nees[0].mean);
}

}  // namespace
}  // namespace helix::estimator
