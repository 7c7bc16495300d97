// The five processes of the loop over real DDS: helix-library-server (a trims-only library built
// here, its gains designed here), helix-smoother, helix-sim (lock-step), helix-estimator and
// helix-controller. A short plan is flown to completion with the truth within a stated distance
// of the plan (measured by a probe against the plan's samples, not by the controller); killing
// the estimator puts the controller in FAILSAFE within 2 control periods of staleness plus one
// period, counted in sim steps; refused requests exit non-zero with the controller's reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "executables.hpp"
#include "process.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;

using namespace helix::test::executables;

namespace {

constexpr int kDomain = 170;

double figure(const std::string& out, const std::string& before) {
  const auto at = out.find(before);
  if (at == std::string::npos) return -1.0;
  return std::stod(out.substr(at + before.size()));
}

TEST(ControllerService, FliesAShortPlanAndFailsSafeWhenTheEstimatorDies) {
  const auto env = isolated_dds_env(kDomain);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("helix-controller-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string library = (dir / "trims.helixlib").string();
  const std::string gains = (dir / "trims.gains.yaml").string();
  {
    Process build({kHelix, "library", "build", "--definition",
                   kSource + "/tests/integration/data/trims-only.yaml", "--out", library},
                  env);
    ASSERT_EQ(build.wait(60s), 0) << build.output();
    Process design({kHelix, "controller", "gains", "--library", library, "--out", gains}, env);
    ASSERT_EQ(design.wait(60s), 0) << design.output();
  }
  Process server({kLibraryServer, "--library", library, "--vehicle",
                  kSource + "/libcore/vehicle/data/lynx.yaml"},
                 env);
  Process smoother({kSmoother}, env);
  // --engage tracking: the lock-step loop runs far faster than a person (or a CLI) reacts.
  Process controller({kController, "--gains", gains, "--lock-step", "--engage", "tracking"}, env);
  auto estimator = std::make_unique<Process>(std::vector<std::string>{kEstimator}, env);
  ASSERT_TRUE(controller.wait_for_output("using library", 30s)) << controller.output();
  ASSERT_TRUE(smoother.wait_for_output("using library", 30s)) << smoother.output();

  // 300 m north at 20 m/s, 50 m up: one level_20 trim (the library has no maneuvers).
  Process client({kPathClient, "--request-id", "5", "--waypoints", "0,0,-50;300,0,-50", "--speeds",
                  "20", "--initial-speed", "20", "--final-speed", "20"},
                 env);
  ASSERT_EQ(client.wait(30s), 0) << client.output();
  ASSERT_NE(client.output().find("status ACCEPTED"), std::string::npos) << client.output();
  ASSERT_TRUE(controller.wait_for_output("plan 5:", 10s)) << controller.output();

  Process probe({kControllerProbe, "lynx-1", "90"}, env);
  ASSERT_TRUE(probe.wait_for_output("probe ready", 10s)) << probe.output();
  Process sim({kSim, "--mode", "lockstep", "--speed", "20", "--altitude", "50",
               "--lockstep-timeout", "30", "--duration", "600", "--run-id", "controller-test"},
              env);
  ASSERT_TRUE(probe.wait_for_output("trajectory complete", 90s))
      << probe.output() << "\n--- controller\n"
      << controller.output() << "\n--- sim\n"
      << sim.output();
  {
    Process hold({kHelix, "control", "hold", "--vehicle-id", "lynx-1"}, env);
    EXPECT_EQ(hold.wait(20s), 0) << hold.output() << controller.output();
    EXPECT_NE(hold.output().find("mode TRIM_HOLD"), std::string::npos) << hold.output();
    Process wrong({kHelix, "control", "track", "--vehicle-id", "lynx-1", "--trajectory", "99"},
                  env);
    EXPECT_NE(wrong.wait(20s), 0);
    EXPECT_NE(wrong.output().find("plan 99 is not the plan held"), std::string::npos)
        << wrong.output();
  }
  estimator.reset();  // SIGKILL: the estimator is gone without a goodbye
  EXPECT_EQ(probe.wait(30s), 0) << probe.output() << controller.output();
  const std::string out = probe.output();
  std::printf("%s", out.c_str());
  // The truth stays within 3 m of the plan (the estimate's own error is ~1 m, docs/estimator.md).
  const double max_error = figure(out, "distance to the plan max ");
  EXPECT_GE(max_error, 0.0) << out;
  EXPECT_LT(max_error, 3.0) << out;
  EXPECT_GT(figure(out, "over "), 100) << "truth samples while tracking";
  // Stale after 2 periods (0.04 s), failsafe within the next one: step L + 3 at most.
  const auto at = out.find("failsafe at step ");
  ASSERT_NE(at, std::string::npos) << out;
  const double after = figure(out.substr(at), ", ");
  EXPECT_GE(after, 1.0) << out;
  EXPECT_LE(after, 3.0) << out;
  EXPECT_TRUE(controller.wait_for_output("FAILSAFE", 5s)) << controller.output();
  controller.terminate();
  EXPECT_EQ(controller.wait(10s), 0) << controller.output();
  std::filesystem::remove_all(dir);
}

}  // namespace
