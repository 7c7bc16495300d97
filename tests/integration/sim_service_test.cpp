// helix-sim over real DDS: lock-step driven by a separate process holds the trim; two lock-step
// runs give identical truth; bad configuration is refused with its reason; a NaN command is
// reported on Health. (helix-replay of a recording: record_test.cpp.)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "executables.hpp"
#include "process.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;

using namespace helix::test::executables;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class SimService : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("helix-sim-service-test-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    ideal_ = path("ideal.yaml");
    std::ofstream(ideal_) << "turbulence: {enabled: false}\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // helix-sim in lock-step for `steps` steps, driven by sim_driver with `driver_args`.
  void lockstep_run(int domain, int steps, const std::vector<std::string>& sim_args,
                    const std::vector<std::string>& driver_args, std::string* driver_out,
                    int* driver_status) {
    std::vector<std::string> sargv{
        kSim, "--mode", "lockstep", "--duration", std::to_string(steps * 0.02), "--run-id", "test"};
    sargv.insert(sargv.end(), sim_args.begin(), sim_args.end());
    Process sim(sargv, isolated_dds_env(domain));
    std::vector<std::string> dargv{kSimDriver, "drive", "--steps", std::to_string(steps)};
    dargv.insert(dargv.end(), driver_args.begin(), driver_args.end());
    Process driver(dargv, isolated_dds_env(domain));
    *driver_status = driver.wait(60s);
    *driver_out = driver.output();
    const int sim_status = sim.wait(20s);
    EXPECT_EQ(sim_status, 0) << sim.output();
    std::printf("%s", driver_out->c_str());
  }

  std::filesystem::path dir_;
  std::string ideal_;
};

// Issue 6 "Done when": started on a library trim (20 m/s level turn at 0.1 rad/s) and fed its
// trim controls by a separate process, the received truth holds the trim over 10 s. Bounds as in
// tests/unit/sim/trim_hold_test.cpp (the model alone drifts ~1e-14): speed and climb 1e-6 m/s,
// turn rate 1e-7 rad/s; DDS carries the doubles unchanged.
TEST_F(SimService, LockStepDrivenByAnotherProcessHoldsTheTrim) {
  std::string out;
  int status = -1;
  lockstep_run(130, 500, {"--config", ideal_, "--speed", "20", "--turn-rate", "0.1"},
               {"--speed", "20", "--turn-rate", "0.1", "--speed-tol", "1e-6", "--climb-tol", "1e-6",
                "--turn-tol", "1e-7"},
               &out, &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("trim hold over 10.00 s (501 states)"), std::string::npos) << out;
}

// Default configuration (turbulence, actuator lag and delay): the run depends on the seed and the
// commands only, not on timing.
TEST_F(SimService, LockStepIsDeterministic) {
  std::string out;
  int status = -1;
  lockstep_run(131, 100, {}, {"--out", path("truth1.csv")}, &out, &status);
  ASSERT_EQ(status, 0) << out;
  lockstep_run(131, 100, {}, {"--out", path("truth2.csv")}, &out, &status);
  ASSERT_EQ(status, 0) << out;
  // 100 steps at 50 Hz, sensors of deploy/sim/default.yaml: IMU 50 Hz, GNSS 5 Hz (0.1 s late),
  // heading 10 Hz, air data 25 Hz (one step late); one sample more or less at the ends.
  int imu = 0, gnss = 0, heading = 0, air_data = 0;
  ASSERT_EQ(std::sscanf(out.substr(out.find("sensors received:")).c_str(),
                        "sensors received: imu %d, gnss %d, heading %d, air_data %d", &imu, &gnss,
                        &heading, &air_data),
            4)
      << out;
  EXPECT_NEAR(imu, 100, 1);
  EXPECT_NEAR(gnss, 10, 1);
  EXPECT_NEAR(heading, 20, 1);
  EXPECT_NEAR(air_data, 50, 1);
  const std::string truth1 = read_text(path("truth1.csv"));
  EXPECT_GT(truth1.size(), 1000u);
  EXPECT_EQ(truth1, read_text(path("truth2.csv"))) << "two lock-step runs differ";
}

TEST_F(SimService, BadConfigurationIsRefusedWithItsReason) {
  const std::string bad = path("bad.yaml");
  std::ofstream(bad) << "control_rate_hz: 50\nturbulence: {enabeld: false}\n";
  struct Case {
    std::vector<std::string> args;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {{"--config", bad}, "enabeld"},
      {{"--speed", "200"}, "initial trim refused: trim not converged"},
      // Was a trim clamped out of its limits, exit 0; and "needs speed >= |climb rate|".
      {{"--altitude", "20000"}, "altitude 20000 m: outside -500..11000 m"},
      {{"--speed", "nan"}, "speed nan m/s: must be a finite number >= 0"},
      {{"--domain", "300"}, "300"},
      {{"--config", path("missing.yaml")}, "missing.yaml"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> argv{kSim, "--mode", "lockstep", "--lockstep-timeout", "2"};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    Process sim(argv, isolated_dds_env(133));
    const int status = sim.wait(60s);
    std::printf("%s", sim.output().c_str());
    EXPECT_NE(status, 0) << sim.output();
    EXPECT_NE(status, -1) << "timed out: " << sim.output();
    EXPECT_NE(sim.output().find(c.reason), std::string::npos) << sim.output();
    EXPECT_NE(sim.output().find("helix-sim: "), std::string::npos) << sim.output();
  }
}

TEST_F(SimService, NanCommandIsHeldAndReportedOnHealth) {
  std::string out;
  int status = -1;
  lockstep_run(134, 100, {"--config", ideal_}, {"--nan-at", "10", "--expect-health", "not finite"},
               &out, &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("health: DEGRADED: command step 10: a1 = nan not finite"), std::string::npos)
      << out;
}

// Without a loop the lock-step sim gives up with a clear error.
TEST_F(SimService, LockStepWithoutCommandsGivesUp) {
  Process sim({kSim, "--mode", "lockstep", "--lockstep-timeout", "1"}, isolated_dds_env(135));
  EXPECT_EQ(sim.wait(30s), 1) << sim.output();
  EXPECT_NE(sim.output().find("lock-step: no ActuatorCommand"), std::string::npos) << sim.output();
}

// SIGTERM while the lock-step sim waits for its loop stops it at once, cleanly (domain 184).
TEST_F(SimService, LockStepStopsOnSigtermBeforeItsLoopMatched) {
  Process sim({kSim, "--mode", "lockstep", "--lockstep-timeout", "60"}, isolated_dds_env(184));
  ASSERT_TRUE(sim.wait_for_output("helix-sim: 'lynx-1' lockstep", 30s)) << sim.output();
  sim.terminate();
  EXPECT_EQ(sim.wait(10s), 0) << sim.output();  // -1 (killed at the timeout) before the fix
  EXPECT_NE(sim.output().find("stopped before the lock-step loop matched"), std::string::npos)
      << sim.output();
}

// SIGTERM while the lock-step sim waits for a step's command (its controller gone after 20
// steps) stops it within a second, not at its 60 s lock-step timeout (domain 185).
TEST_F(SimService, LockStepStopsOnSigtermWhileWaitingForACommand) {
  Process sim({kSim, "--mode", "lockstep", "--duration", "10", "--lockstep-timeout", "60"},
              isolated_dds_env(185));
  // The driver answers 20 steps, then gives up on the sim's end (1 s without progress) and exits.
  Process driver({kSimDriver, "drive", "--steps", "20", "--timeout", "1"}, isolated_dds_env(185));
  driver.wait(60s);
  ASSERT_NE(driver.output().find("answered 20 steps"), std::string::npos)
      << driver.output() << sim.output();
  const auto asked = std::chrono::steady_clock::now();
  sim.terminate();
  EXPECT_EQ(sim.wait(10s), 0) << sim.output();
  EXPECT_LT(std::chrono::steady_clock::now() - asked, 1s) << sim.output();
  EXPECT_NE(sim.output().find("finished at step 20"), std::string::npos) << sim.output();
}

// Commands for another vehicle or of another schema version are ignored: the lock-step sim
// never gets its step-0 command and gives up.
TEST_F(SimService, LockStepIgnoresOtherVehiclesAndSchemaVersions) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--command-vehicle-id", "lynx-2"},
        std::vector<std::string>{"--schema-version", "999"}}) {
    Process sim({kSim, "--mode", "lockstep", "--lockstep-timeout", "1", "--config", ideal_},
                isolated_dds_env(140));
    std::vector<std::string> dargv{kSimDriver, "drive", "--steps", "10", "--timeout", "3"};
    dargv.insert(dargv.end(), args.begin(), args.end());
    Process driver(dargv, isolated_dds_env(140));
    EXPECT_EQ(sim.wait(30s), 1) << sim.output();
    EXPECT_NE(sim.output().find("no ActuatorCommand for 'lynx-1' with sim_step = 0"),
              std::string::npos)
        << sim.output();
    EXPECT_NE(driver.wait(30s), 0) << driver.output();
  }
}

// Real time: 1 s of sim time takes about 1 s of wall time (steady schedule).
TEST_F(SimService, RealTimeKeepsTheWallClock) {
  Process sim({kSim, "--config", ideal_, "--duration", "1"}, isolated_dds_env(137));
  EXPECT_EQ(sim.wait(30s), 0) << sim.output();
  const auto out = sim.output();
  double sim_time = 0.0, wall = 0.0;
  unsigned long long step = 0;
  ASSERT_EQ(std::sscanf(out.substr(out.find("finished at step")).c_str(),
                        "finished at step %llu (%lf s sim, %lf s wall)", &step, &sim_time, &wall),
            3)
      << out;
  std::printf("real time: %llu steps, %.3f s sim in %.3f s wall\n", step, sim_time, wall);
  EXPECT_EQ(step, 50u);
  EXPECT_GT(wall, 0.97);
  EXPECT_LT(wall, 1.5);
}

// Real time: one command, then silence: the sim holds it (zero-order hold); the actuators
// (default lag 0.05 s, rate limit 0.5 rad/s, one step delay) settle on it.
// One command, then none: the sim holds it (the driver checks the actuators settle on it) and,
// once the command stream's 200 ms deadline passes, says the stream is lost (its failsafe: hold
// the last controls) on health and stderr, at the first step after the deadline.
TEST_F(SimService, RealTimeHoldsTheLastCommandAndReportsTheLostStream) {
  Process driver({kSimDriver, "hold", "--timeout", "30"}, isolated_dds_env(139));
  ASSERT_TRUE(driver.wait_for_output("driver ready", 20s)) << driver.output();
  Process sim({kSim, "--config", ideal_, "--duration", "2"}, isolated_dds_env(139));
  EXPECT_EQ(sim.wait(30s), 0) << sim.output();
  EXPECT_EQ(driver.wait(30s), 0) << driver.output();
  std::printf("%s", driver.output().c_str());
  EXPECT_NE(sim.output().find("command stream lost: no ActuatorCommand for 0.2"), std::string::npos)
      << sim.output();
}

// Real time: runs on the wall clock until SIGTERM, exits 0.
TEST_F(SimService, RealTimeStopsCleanlyOnSigterm) {
  Process sim({kSim, "--config", ideal_}, isolated_dds_env(136));
  ASSERT_TRUE(sim.wait_for_output("running", 30s)) << sim.output();
  std::this_thread::sleep_for(500ms);
  sim.terminate();
  EXPECT_EQ(sim.wait(20s), 0) << sim.output();
  EXPECT_NE(sim.output().find("finished at step"), std::string::npos) << sim.output();
}

}  // namespace
