// The five processes of the loop over real DDS: helix-library-server (a trims-only library built
// here, its gains designed here), helix-smoother, helix-sim (lock-step), helix-estimator and
// helix-controller. A short plan is flown to completion with the truth within a stated distance
// of the plan (measured by a probe against the plan's samples, not by the controller); killing
// the estimator puts the controller in FAILSAFE within 2 control periods of staleness plus one
// period, counted in sim steps; refused requests exit non-zero with the controller's reason.
// Restarts (kill -9, then a new process): a restarted estimator re-initialises and the
// controller stays in FAILSAFE until asked to track again; a restarted controller gets the
// durable plan back and, on request, tracks it from the plan's closest point.
// Killing the simulator: the controller and the estimator report the vehicle lost on health.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "executables.hpp"
#include "process.hpp"

using helix::test::figure;
using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;

using namespace helix::test::executables;

namespace {

// Output printed after `from` characters (what a process said since a point of the test).
std::string since(const Process& p, std::size_t from) { return p.output().substr(from); }

// The probe's last period of tracking: where it started (goal sample time, sim step), the truth's
// distance to the plan at its start and at most, and the steps it took to come within 3 m.
struct TrackingPeriod {
  double goal_t = -1.0, start_step = -1.0, at_start = -1.0, max = -1.0, settle_steps = -1.0;
};
TrackingPeriod last_period(const std::string& out) {
  TrackingPeriod p;
  const auto from = out.rfind("tracking from goal sample ");
  const auto steps = out.rfind("tracking steps ");
  if (from == std::string::npos || steps == std::string::npos) return p;
  p.goal_t = figure(out.substr(from), "(goal t ");
  p.start_step = figure(out.substr(from), ") at step ");
  p.at_start = figure(out.substr(steps), "distance to the plan ");
  p.max = figure(out.substr(steps), "at the start, max ");
  p.settle_steps = figure(out.substr(steps), " m from ");
  return p;
}

// Tracking resumed after a fault: from the plan's closest point (the vehicle flew on at the
// plan's 20 m/s, so the goal's time is the sim time, 50 Hz steps, within 5 s; not the plan's
// start), the truth off the plan by what it drifted meanwhile (6-32 m measured: the held trim
// has no position loop), within 3 m of it again for good before 100 s (5000 steps) of the
// plan's remaining 250 s, and to its end (measured: 3.5-42 s, the drift compensator's pace).
void expect_resumed_from_the_closest_point(const std::string& out) {
  const TrackingPeriod p = last_period(out);
  ASSERT_GE(p.goal_t, 0.0) << out;
  EXPECT_GT(p.goal_t, 5.0) << out;
  EXPECT_NEAR(p.goal_t, 0.02 * p.start_step, 5.0) << out;
  EXPECT_GE(p.settle_steps, 0.0) << out;
  EXPECT_LT(p.settle_steps, 5000.0) << out;
}

// A trims-only library and its gains, made in a folder of the test's own.
class ControllerService : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("helix-controller-test-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    library_ = (dir_ / "trims.helixlib").string();
    gains_ = (dir_ / "trims.gains.yaml").string();
    const std::map<std::string, std::string> env;  // no DDS: files only
    Process build({kHelix, "library", "build", "--definition",
                   kSource + "/tests/integration/data/trims-only.yaml", "--out", library_},
                  env);
    ASSERT_EQ(build.wait(60s), 0) << build.output();
    Process design({kHelix, "controller", "gains", "--library", library_, "--out", gains_}, env);
    ASSERT_EQ(design.wait(60s), 0) << design.output();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // helix-library-server serving the trims and helix-smoother planning on them, on `env`'s domain.
  void start_planning(const std::map<std::string, std::string>& env) {
    server_ = std::make_unique<Process>(
        std::vector<std::string>{kLibraryServer, "--library", library_, "--vehicle",
                                 kSource + "/libcore/vehicle/data/lynx.yaml"},
        env);
    smoother_ = std::make_unique<Process>(std::vector<std::string>{kSmoother}, env);
  }

  // Once `controller` and the smoother hold the library: plan `request_id`, `north_m` north at
  // 20 m/s, 50 m up (one level_20 trim: the library has no maneuvers), held by `controller`.
  void plan_north(const std::map<std::string, std::string>& env, Process& controller,
                  int request_id, int north_m) {
    ASSERT_TRUE(controller.wait_for_output("using library", 30s)) << controller.output();
    ASSERT_TRUE(smoother_->wait_for_output("using library", 30s)) << smoother_->output();
    const std::string id = std::to_string(request_id);
    Process client({kPathClient, "--request-id", id, "--waypoints",
                    "0,0,-50;" + std::to_string(north_m) + ",0,-50", "--speeds", "20",
                    "--initial-speed", "20", "--final-speed", "20"},
                   env);
    ASSERT_EQ(client.wait(30s), 0) << client.output();
    ASSERT_NE(client.output().find("status ACCEPTED"), std::string::npos) << client.output();
    ASSERT_TRUE(controller.wait_for_output("plan " + id + ":", 10s)) << controller.output();
  }

  // helix-sim in lock-step at the plan's start (level_20, 50 m up) for `duration_s` of sim time.
  static std::unique_ptr<Process> lock_step_sim(const std::map<std::string, std::string>& env,
                                                int duration_s, const std::string& run_id) {
    return std::make_unique<Process>(
        std::vector<std::string>{kSim, "--mode", "lockstep", "--speed", "20", "--altitude", "50",
                                 "--lockstep-timeout", "30", "--duration",
                                 std::to_string(duration_s), "--run-id", run_id},
        env);
  }

  std::filesystem::path dir_;
  std::string library_, gains_;
  std::unique_ptr<Process> server_, smoother_;
};

TEST_F(ControllerService, FliesAShortPlanAndFailsSafeWhenTheEstimatorDies) {
  const auto env = isolated_dds_env(170);
  start_planning(env);
  // --engage tracking: the lock-step loop runs far faster than a person (or a CLI) reacts.
  Process controller({kController, "--gains", gains_, "--lock-step", "--engage", "tracking"}, env);
  auto estimator = std::make_unique<Process>(std::vector<std::string>{kEstimator}, env);
  plan_north(env, controller, 5, 300);
  if (HasFatalFailure()) return;

  Process probe({kControllerProbe, "lynx-1", "90"}, env);
  ASSERT_TRUE(probe.wait_for_output("probe ready", 10s)) << probe.output();
  const auto sim = lock_step_sim(env, 600, "controller-test");
  ASSERT_TRUE(probe.wait_for_output("trajectory complete", 90s))
      << probe.output() << "\n--- controller\n"
      << controller.output() << "\n--- sim\n"
      << sim->output();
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
  // Stale after 2 periods (0.04 s), failsafe within the next one: step L + 3 at most, L the last
  // estimate the controller held (by the command's stamps); the probe's last estimate may be one
  // older (an estimate sent to the controller just before the kill, not yet to the probe).
  const auto at = out.find("failsafe at step ");
  ASSERT_NE(at, std::string::npos) << out;
  const double after = figure(out.substr(at), ", ");
  const double held = figure(out.substr(at), "), ");
  EXPECT_GE(held, 1.0) << out;
  EXPECT_LE(held, 3.0) << out;
  EXPECT_GE(after, held) << out;
  EXPECT_LE(after, held + 1.0) << out;
  EXPECT_TRUE(controller.wait_for_output("FAILSAFE", 5s)) << controller.output();
  controller.terminate();
  EXPECT_EQ(controller.wait(10s), 0) << controller.output();
}

// The simulator killed mid-flight: the controller and the estimator both report the vehicle on
// their health, silent (DEGRADED: no SimClock, no IMU sample for 1 s) and then gone (ERROR: DDS
// drops the dead peer's writers after the participant lease, 5 s), and keep running.
TEST_F(ControllerService, ReportsTheVehicleLostWhenTheSimDies) {
  const auto env = isolated_dds_env(178);
  start_planning(env);
  Process controller({kController, "--gains", gains_, "--lock-step", "--engage", "tracking"}, env);
  Process estimator({kEstimator}, env);
  plan_north(env, controller, 7, 3000);
  if (HasFatalFailure()) return;
  auto sim = lock_step_sim(env, 600, "vehicle-lost-test");
  ASSERT_TRUE(controller.wait_for_output("engaged tracking", 30s)) << controller.output();
  std::this_thread::sleep_for(1s);
  ASSERT_EQ(controller.output().find("the vehicle is"), std::string::npos) << controller.output();
  const auto killed = std::chrono::steady_clock::now();
  const auto since_kill = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  };
  sim.reset();  // SIGKILL
  double silent[2] = {-1, -1}, gone[2] = {-1, -1};
  Process* service[2] = {&controller, &estimator};
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(service[i]->wait_for_output("the vehicle is silent", 10s)) << service[i]->output();
    silent[i] = since_kill();
  }
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(service[i]->wait_for_output("the vehicle is gone", 10s)) << service[i]->output();
    gone[i] = since_kill();
  }
  std::printf(
      "sim killed: the vehicle silent on the controller's health after %.2f s, the "
      "estimator's %.2f s; gone after %.2f s and %.2f s\n",
      silent[0], silent[1], gone[0], gone[1]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(silent[i], 1.5) << i;
    EXPECT_LT(gone[i], 7.0) << i;
  }
  controller.terminate();
  EXPECT_EQ(controller.wait(10s), 0) << controller.output();
  estimator.terminate();
  EXPECT_EQ(estimator.wait(10s), 0) << estimator.output();
}

// The estimator killed mid-flight: the controller goes FAILSAFE (holds the level trim); a new
// estimator re-initialises from the live sensor stream (health OK) while the controller stays in
// FAILSAFE, unattended; `helix control track` re-engages tracking from the plan's closest point
// and the plan is flown to its end, the truth back within 3 m of it.
TEST_F(ControllerService, ARestartedEstimatorReinitialisesAndTrackingResumesOnlyOnRequest) {
  const auto env = isolated_dds_env(171);
  start_planning(env);
  Process controller({kController, "--gains", gains_, "--lock-step", "--engage", "tracking"}, env);
  auto estimator = std::make_unique<Process>(std::vector<std::string>{kEstimator}, env);
  // 6 km (300 s of flight): long enough to still be under way after the restart.
  plan_north(env, controller, 7, 6000);
  if (HasFatalFailure()) return;
  Process probe({kControllerProbe, "lynx-1", "170"}, env);
  ASSERT_TRUE(probe.wait_for_output("probe ready", 10s)) << probe.output();
  const auto sim = lock_step_sim(env, 900, "estimator-restart");
  ASSERT_TRUE(controller.wait_for_output("engaged tracking", 60s))
      << controller.output() << "\n--- sim\n"
      << sim->output();

  const std::size_t before_kill = controller.output().size();
  estimator.reset();  // SIGKILL
  ASSERT_TRUE(controller.wait_for_output("FAILSAFE", 10s, before_kill)) << controller.output();
  const std::size_t failsafe_at = controller.output().size();
  const auto restarted = std::chrono::steady_clock::now();
  estimator = std::make_unique<Process>(std::vector<std::string>{kEstimator}, env);
  const bool initialised = estimator->wait_for_output("health 1: ", 30s);
  std::printf("restarted estimator: health OK after %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - restarted).count());
  ASSERT_TRUE(initialised) << estimator->output() << "\n--- sim\n"
                           << sim->output() << "\n--- controller\n"
                           << controller.output();
  // Unattended, the controller stays in FAILSAFE with a usable estimate (its health does not
  // leave ERROR; --engage acts only once, from IDLE).
  std::this_thread::sleep_for(1s);
  EXPECT_EQ(since(controller, failsafe_at).find("health 1"), std::string::npos)
      << since(controller, failsafe_at);
  EXPECT_EQ(since(controller, failsafe_at).find("engaged"), std::string::npos)
      << since(controller, failsafe_at);

  Process track({kHelix, "control", "track", "--vehicle-id", "lynx-1", "--timeout", "20",
                 "--until-complete", "120"},
                env);
  EXPECT_EQ(track.wait(150s), 0) << track.output() << "\n--- controller\n"
                                 << controller.output() << "\n--- estimator\n"
                                 << estimator->output();
  EXPECT_NE(track.output().find("mode TRACKING"), std::string::npos) << track.output();
  EXPECT_NE(track.output().find("plan complete"), std::string::npos) << track.output();
  ASSERT_TRUE(probe.wait_for_output("trajectory complete", 30s)) << probe.output();
  estimator.reset();  // the probe ends on the failsafe that follows
  EXPECT_EQ(probe.wait(30s), 0) << probe.output();
  const std::string out = probe.output();
  std::printf("%s", out.c_str());
  expect_resumed_from_the_closest_point(out);
  controller.terminate();
  EXPECT_EQ(controller.wait(10s), 0) << controller.output();
}

// The controller killed mid-flight, lock-step: the sim waits for the answer to its step (its
// SimClock repeated every 0.5 s) up to --lockstep-timeout; a new controller (--engage trim_hold)
// gets the library and the durable plan, answers the step and holds the level trim, and only
// `helix control track` makes it track, from the plan's closest point, not its start: the plan
// is flown to its end with the truth back within 3 m of it.
TEST_F(ControllerService,
       ARestartedControllerGetsThePlanBackAndTracksOnRequestFromTheClosestPoint) {
  const auto env = isolated_dds_env(172);
  start_planning(env);
  Process estimator({kEstimator}, env);
  auto controller =
      std::make_unique<Process>(std::vector<std::string>{kController, "--gains", gains_,
                                                         "--lock-step", "--engage", "tracking"},
                                env);
  plan_north(env, *controller, 9, 6000);
  if (HasFatalFailure()) return;
  const auto sim = lock_step_sim(env, 900, "controller-restart");
  ASSERT_TRUE(controller->wait_for_output("engaged tracking", 60s))
      << controller->output() << "\n--- sim\n"
      << sim->output();
  controller.reset();  // SIGKILL, mid-flight

  controller =
      std::make_unique<Process>(std::vector<std::string>{kController, "--gains", gains_,
                                                         "--lock-step", "--engage", "trim_hold"},
                                env);
  ASSERT_TRUE(controller->wait_for_output("plan 9:", 30s)) << controller->output();
  Process probe({kControllerProbe, "lynx-1", "170"}, env);
  ASSERT_TRUE(probe.wait_for_output("probe ready", 10s)) << probe.output();
  // The loop runs again, the vehicle held on its trim and not tracked until asked.
  ASSERT_TRUE(controller->wait_for_output("engaged trim_hold", 30s)) << controller->output();
  std::this_thread::sleep_for(1s);
  EXPECT_EQ(controller->output().find("engaged tracking"), std::string::npos)
      << controller->output();
  EXPECT_EQ(sim->output().find("no ActuatorCommand"), std::string::npos) << sim->output();

  Process track({kHelix, "control", "track", "--vehicle-id", "lynx-1", "--timeout", "20",
                 "--until-complete", "120"},
                env);
  EXPECT_EQ(track.wait(150s), 0) << track.output() << "\n--- controller\n"
                                 << controller->output() << "\n--- sim\n"
                                 << sim->output();
  EXPECT_NE(track.output().find("mode TRACKING"), std::string::npos) << track.output();
  EXPECT_NE(track.output().find("plan complete"), std::string::npos) << track.output();
  ASSERT_TRUE(probe.wait_for_output("trajectory complete", 30s)) << probe.output();
  const std::string out = probe.output();
  std::printf("%s", out.c_str());
  expect_resumed_from_the_closest_point(out);
  controller->terminate();
  EXPECT_EQ(controller->wait(10s), 0) << controller->output();
}

}  // namespace
