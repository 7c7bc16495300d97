// helix-sim (lock-step) and helix-estimator as separate processes over real DDS, the probe in
// the controller's seat answering each step only once its estimate has arrived: the estimate
// stays within its 3-sigma bounds of the truth over a manoeuvring flight, and once the sim is
// killed the estimator's health says DEGRADED 1 s after the last sample (its silence watchdog)
// and ERROR once the sim's writers lose their liveliness (the participant lease, 5 s).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "executables.hpp"
#include "process.hpp"

using helix::test::figure;
using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;

using namespace helix::test::executables;

namespace {

TEST(EstimatorService, LockStepEstimateStaysWithinItsBoundsAndNoticesTheSimDying) {
  const auto env = isolated_dds_env(160);
  Process estimator({kEstimator}, env);
  auto sim = std::make_unique<Process>(
      std::vector<std::string>{kSim, "--mode", "lockstep", "--speed", "20", "--altitude", "150",
                               "--lockstep-timeout", "60", "--run-id", "estimator-test"},
      env);
  Process probe({kEstimatorProbe, "--steps", "3000", "--watch-health", "10"}, env);
  ASSERT_TRUE(probe.wait_for_output("stopped answering", 180s))
      << probe.output() << "\n--- sim\n"
      << sim->output() << "\n--- estimator\n"
      << estimator.output();
  sim.reset();  // SIGKILL: the vehicle is gone without a goodbye
  EXPECT_EQ(probe.wait(20s), 0) << probe.output();
  const std::string out = probe.output();
  std::printf("%s", out.c_str());
  EXPECT_NE(out.find("3000 steps"), std::string::npos);
  for (const char* axis : {"r_ned.x", "r_ned.y", "r_ned.z", "v_ned.x", "v_ned.y", "v_ned.z",
                           "attitude.phi", "attitude.theta", "attitude.psi"}) {
    const auto at = out.find(std::string("  ") + axis + " ");
    ASSERT_NE(at, std::string::npos) << axis;
    char label[32];
    double percent = 0.0, worst = 0.0;
    ASSERT_EQ(std::sscanf(out.c_str() + at, " %31s within 3 sigma %lf %%, worst %lf sigma", label,
                          &percent, &worst),
              3)
        << axis;
    EXPECT_GE(percent, 98.0) << axis;
    EXPECT_LT(worst, 5.0) << axis;
  }
  EXPECT_LT(figure(out, "usable, "), 10) << "initialising estimates";
  const double degraded = figure(out, "health DEGRADED ");
  const double error = figure(out, "health ERROR ");
  EXPECT_GT(degraded, 0.0) << out;
  EXPECT_LT(degraded, 1.5) << out;
  EXPECT_GT(error, 0.0) << out;
  EXPECT_LT(error, 7.0) << out;
  estimator.terminate();
  EXPECT_EQ(estimator.wait(10s), 0) << estimator.output();
}

}  // namespace
