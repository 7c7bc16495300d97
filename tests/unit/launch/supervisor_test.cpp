// The supervisor's decisions, event by event: start order with dependencies and readiness, the
// jobs in sequence, and every way a run ends (last job, failed job, a process dying, readiness
// or job timeout, a signal) with its exit status and a reason naming the culprit.
#include <gtest/gtest.h>

#include <csignal>

#include "launch/supervisor.hpp"

namespace hl = helix::launch;
using Kind = hl::Action::Kind;

namespace {

hl::SystemFile system_of(const std::string& yaml) {
  auto r = hl::parse_system(yaml, "sys.yaml");
  EXPECT_TRUE(r.ok()) << r.reason;
  return r.system;
}

// server (healthy) <- smoother (healthy); monitor (started); jobs plan, fly.
const char* kSystem = R"(
processes:
  - name: smoother
    executable: helix-smoother
    depends_on: [server]
    ready: {health: helix-smoother, timeout: 10}
  - name: server
    executable: helix-library-server
    ready: {health: "helix-library-server/*", timeout: 5}
  - name: monitor
    executable: helix
jobs:
  - {name: plan, executable: helix, timeout: 20}
  - {name: fly, executable: helix}
)";

constexpr std::size_t kSmoother = 0, kServer = 1, kMonitor = 2;

// Starts server and monitor, makes the server healthy, starts the smoother and makes it healthy.
void bring_up(hl::Supervisor& s) {
  EXPECT_EQ(s.next(0.0).kind, Kind::kStartProcess);
  s.process_started(kServer, 100, 0.0);
  const hl::Action monitor = s.next(0.0);
  EXPECT_EQ(monitor.kind, Kind::kStartProcess);
  EXPECT_EQ(monitor.index, kMonitor);
  s.process_started(kMonitor, 101, 0.0);
  EXPECT_EQ(s.next(0.1).kind, Kind::kNone);  // the smoother waits for the server
  s.process_healthy(kServer);
  const hl::Action smoother = s.next(1.0);
  EXPECT_EQ(smoother.kind, Kind::kStartProcess);
  EXPECT_EQ(smoother.index, kSmoother);
  s.process_started(kSmoother, 102, 1.0);
  EXPECT_EQ(s.next(1.5).kind, Kind::kNone);
  s.process_healthy(kSmoother);
}

// The run stops at time t with the exit code and the reason given.
void expect_stop(hl::Supervisor& s, double t, int exit_code, const std::string& reason) {
  EXPECT_EQ(s.next(t).kind, Kind::kStop);
  EXPECT_EQ(s.exit_code(), exit_code);
  EXPECT_EQ(s.reason(), reason);
}

}  // namespace

TEST(Supervisor, StartsInDependencyOrderThenRunsTheJobsInSequence) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system);
  const hl::Action first = s.next(0.0);
  ASSERT_EQ(first.kind, Kind::kStartProcess);
  EXPECT_EQ(first.index, kServer);  // the smoother depends on it
  s.process_started(kServer, 100, 0.0);
  EXPECT_EQ(s.process_state(kServer), hl::UnitState::kRunning);
  const hl::Action monitor = s.next(0.0);
  s.process_started(monitor.index, 101, 0.0);
  EXPECT_EQ(s.process_state(kMonitor), hl::UnitState::kReady);  // 'started' readiness
  s.process_healthy(kServer);
  s.process_started(s.next(1.0).index, 102, 1.0);
  EXPECT_FALSE(s.all_ready());
  EXPECT_EQ(s.next(2.0).kind, Kind::kNone);  // no job before every process is ready
  s.process_healthy(kSmoother);
  EXPECT_TRUE(s.all_ready());
  const hl::Action plan = s.next(2.0);
  ASSERT_EQ(plan.kind, Kind::kStartJob);
  EXPECT_EQ(plan.index, 0u);
  s.job_started(0, 200, 2.0);
  EXPECT_EQ(s.next(3.0).kind, Kind::kNone);  // one job at a time
  s.job_exited(0, {0, 0}, 4.0);
  const hl::Action fly = s.next(4.0);
  ASSERT_EQ(fly.kind, Kind::kStartJob);
  EXPECT_EQ(fly.index, 1u);
  s.job_started(1, 201, 4.0);
  s.job_exited(1, {0, 0}, 9.0);
  EXPECT_EQ(s.next(9.0).kind, Kind::kStop);
  EXPECT_EQ(s.next(9.0).kind, Kind::kNone);  // kStop once
  EXPECT_EQ(s.exit_code(), 0);
  EXPECT_EQ(s.reason(), "the last job, 'fly', succeeded");
  EXPECT_EQ(s.failed_unit(), "");
}

TEST(Supervisor, AFailedJobEndsTheRunWithItsStatus) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system);
  bring_up(s);
  s.job_started(s.next(2.0).index, 200, 2.0);
  s.job_exited(0, {3, 0}, 2.5);
  expect_stop(s, 2.5, 3, "job 'plan' exited with status 3 after 0.5 s");  // fly never starts
  EXPECT_EQ(s.failed_unit(), "plan");
  EXPECT_EQ(s.job_state(1), hl::UnitState::kWaiting);
}

TEST(Supervisor, AJobKilledByASignalGivesTheShellStatus) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system);
  bring_up(s);
  s.job_started(s.next(2.0).index, 200, 2.0);
  s.job_exited(0, {0, SIGSEGV}, 3.0);
  expect_stop(s, 3.0, 128 + SIGSEGV, "job 'plan' killed by signal 11 (SIGSEGV) after 1 s");
}

TEST(Supervisor, AProcessDyingEndsTheRunNamingIt) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system);
  bring_up(s);
  s.job_started(s.next(2.0).index, 200, 2.0);
  s.process_exited(kServer, {0, SIGKILL}, 6.0);
  EXPECT_EQ(s.next(6.0).kind, Kind::kStop);
  EXPECT_EQ(s.exit_code(), 1);
  EXPECT_EQ(s.reason(),
            "process 'server' (helix-library-server, pid 100) killed by signal 9 (SIGKILL) 6 s "
            "after its start");
  EXPECT_EQ(s.failed_unit(), "server");
  // What happens while stopping does not change the verdict.
  s.process_exited(kSmoother, {0, SIGTERM}, 6.1);
  s.job_exited(0, {0, 0}, 6.2);
  EXPECT_EQ(s.exit_code(), 1);
  EXPECT_EQ(s.failed_unit(), "server");
}

TEST(Supervisor, AProcessExitingCleanlyBeforeReadinessIsAFailureToo) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system);
  s.process_started(s.next(0.0).index, 100, 0.0);
  s.process_exited(kServer, {0, 0}, 0.25);
  EXPECT_EQ(s.next(0.3).kind, Kind::kStop);
  EXPECT_EQ(s.exit_code(), 1);
  EXPECT_EQ(s.reason(),
            "process 'server' (helix-library-server, pid 100) exited with status 0 0.25 s after "
            "its start, before it was ready");
}

TEST(Supervisor, ReadinessTimesOut) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system);
  s.process_started(s.next(0.0).index, 100, 0.0);
  s.process_started(s.next(0.0).index, 101, 0.0);
  EXPECT_EQ(s.next(5.0).kind, Kind::kNone);  // the timeout is 5 s: not yet
  EXPECT_EQ(s.next(5.01).kind, Kind::kStop);
  EXPECT_EQ(s.exit_code(), 1);
  EXPECT_EQ(s.reason(),
            "process 'server' (pid 100) not ready within 5 s: no heartbeat of "
            "'helix-library-server/*' from it in state OK on helix/health");
  EXPECT_EQ(s.failed_unit(), "server");
}

TEST(Supervisor, AJobTimesOut) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system);
  bring_up(s);
  s.job_started(s.next(2.0).index, 200, 2.0);
  EXPECT_EQ(s.next(22.0).kind, Kind::kNone);
  expect_stop(s, 22.5, 1, "job 'plan' did not finish within 20 s");
}

TEST(Supervisor, TheWholeLaunchHasATimeLimit) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system, 30.0);
  bring_up(s);
  s.job_started(s.next(2.0).index, 200, 2.0);
  EXPECT_EQ(s.next(22.5).kind, Kind::kStop);  // the job's own limit (20 s) comes first
  EXPECT_EQ(s.reason(), "job 'plan' did not finish within 20 s");
  hl::Supervisor idle(system, 30.0);
  idle.process_started(idle.next(0.0).index, 100, 0.0);
  idle.process_healthy(kServer);
  EXPECT_EQ(idle.next(29.0).kind, Kind::kStartProcess);
  EXPECT_EQ(idle.next(30.5).kind, Kind::kStop);
  EXPECT_EQ(idle.exit_code(), 1);
  EXPECT_EQ(idle.reason(), "the launch did not end within 30 s");
}

TEST(Supervisor, ASignalStopsEverything) {
  const hl::SystemFile system = system_of(kSystem);
  hl::Supervisor s(system);
  s.process_started(s.next(0.0).index, 100, 0.0);
  s.stop_requested(SIGINT);
  expect_stop(s, 0.1, 130, "stopped by SIGINT");  // the monitor is never started
  EXPECT_TRUE(s.stopping());
}

TEST(Supervisor, WithoutJobsItRunsUntilStopped) {
  const hl::SystemFile system =
      system_of("processes:\n  - {name: a, executable: x}\n  - {name: b, executable: y}\n");
  hl::Supervisor s(system);
  s.process_started(s.next(0.0).index, 10, 0.0);
  s.process_started(s.next(0.0).index, 11, 0.0);
  EXPECT_TRUE(s.all_ready());
  EXPECT_EQ(s.next(1000.0).kind, Kind::kNone);
  s.stop_requested(SIGTERM);
  EXPECT_EQ(s.next(1000.0).kind, Kind::kStop);
  EXPECT_EQ(s.exit_code(), 128 + SIGTERM);
}

TEST(Supervisor, ExitDescriptionsAndLogTails) {
  EXPECT_EQ(hl::describe({2, 0}), "exited with status 2");
  EXPECT_EQ(hl::describe({0, SIGTERM}), "killed by signal 15 (SIGTERM)");
  EXPECT_EQ(hl::shell_status({0, SIGKILL}), 137);
  EXPECT_EQ(hl::last_lines("a\nb\nc\nd\n", 2), "c\nd");
  EXPECT_EQ(hl::last_lines("a\nb\n\n\n", 1), "b");
  EXPECT_EQ(hl::last_lines("only", 5), "only");
  EXPECT_EQ(hl::last_lines("a\nb", 0), "");
  EXPECT_EQ(hl::last_lines("", 3), "");
}
