// Reproducibility: the same seed gives a bit-identical run (truth and sensors) with noise,
// turbulence, lags and delays; another seed gives other noise; lock-step indexing and time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "sim/simulator.hpp"
#include "sim_test_support.hpp"

namespace helix::sim {
namespace {

SimConfig noisy(std::uint64_t seed) {
  SimConfig config;  // paper defaults: noise, turbulence on, lags, delays
  config.seed = seed;
  config.wind_ned = Vec3(3.0, -2.0, 0.0);
  return config;
}

// 3 s from the level trim with a new command every step (the sine makes CVODE restart).
std::vector<double> record(Simulator& sim) {
  const vehicle::TrimResult& trim = test::level_trim();
  sim.reset(trim.state, trim.controls);
  std::vector<double> trace;
  for (int k = 0; k < 150; ++k) {
    vehicle::Controls<double> u = trim.controls;
    u.b1 += 0.003 * std::sin(2.0 * sim.time());
    const StepOutput& out = sim.step(u);
    EXPECT_TRUE(out.ok()) << out.reason;
    const StateVector x = pack(out.truth.state);
    trace.insert(trace.end(), x.begin(), x.end());
    trace.push_back(out.sensors.imu.angular_rate_body.x());
    trace.push_back(out.sensors.gnss.position_ned.y());
    trace.push_back(out.sensors.air_data.airspeed);
    trace.push_back(out.truth.wind_ned.z());
  }
  return trace;
}

std::vector<double> record(std::uint64_t seed) {
  Simulator sim(test::lynx(), noisy(seed));
  return record(sim);
}

TEST(Determinism, SameSeedIsBitIdentical) {
  const std::vector<double> a = record(11);
  const std::vector<double> b = record(11);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(Determinism, ResetRepeatsAFreshRunExactly) {
  Simulator sim(test::lynx(), noisy(11));
  const std::vector<double> first = record(sim);
  const std::vector<double> second = record(sim);
  const std::vector<double> fresh = record(11);
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(first.data(), fresh.data(), first.size() * sizeof(double)), 0);
}

TEST(Determinism, OtherSeedGivesOtherNoise) {
  const std::vector<double> a = record(11);
  const std::vector<double> b = record(12);
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
  EXPECT_GT(differing, static_cast<int>(a.size() / 2));
}

TEST(Determinism, StepIndexAndTimeAdvanceExactlyOneStep) {
  Simulator sim(test::lynx(), ideal_config());
  const vehicle::TrimResult& trim = test::level_trim();
  sim.reset(trim.state, trim.controls);
  EXPECT_EQ(sim.step_index(), 0u);
  for (int k = 1; k <= 7; ++k) {
    sim.step(trim.controls);
    EXPECT_EQ(sim.step_index(), static_cast<std::uint64_t>(k));
    EXPECT_EQ(sim.time(), k * 0.02);
  }
}

}  // namespace
}  // namespace helix::sim
