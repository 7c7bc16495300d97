// helix launch with real services over real DDS (tests/integration/data/launch-plan.yaml):
// helix-library-server and helix-smoother started in order and found ready on helix/health,
// then `helix plan --remote` as the job plans exactly as `helix plan` plans the file; a service
// killed with SIGKILL while the system runs ends the launch naming it, with its log; SIGINT to
// the launcher stops everything. After each, no process of any group the launcher made is left.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "executables.hpp"
#include "launch_output.hpp"
#include "process.hpp"

using namespace helix::test;
using namespace helix::test::executables;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

const std::string kSystem = kSource + "/tests/integration/data/launch-plan.yaml";

// The DDS isolation of every test, and the services found on PATH as the system file names them.
std::map<std::string, std::string> launch_env(int domain) {
  return helix::test::launch_env(domain, kServicePath);
}

// A run folder holding the kinematic library the system file's server serves.
std::string run_folder(const std::string& test, int domain) {
  const fs::path dir =
      fs::temp_directory_path() / ("helix-launch-" + test + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  Process make({kHelix, "library", "kinematic", "--out", (dir / "kinematic.helixlib").string()},
               helix::test::isolated_dds_env(domain));
  EXPECT_EQ(make.wait(60s), 0) << make.output();
  return dir.string();
}

std::string read(const std::string& path) { return helix::test::read_text(path); }

double json_number(const std::string& out, const std::string& key) {
  const auto at = out.find("\"" + key + "\": ");
  if (at == std::string::npos) return -1.0;
  return std::stod(out.substr(at + key.size() + 4));
}

// A launch of the system on `domain` in its own run folder, held up by its `hold` job for a
// minute: returned once that job runs.
struct HeldLaunch {
  HeldLaunch(const std::string& test, int domain)
      : run(run_folder(test, domain)),
        process({kHelix, "launch", kSystem, "--run-dir", run, "--domain", std::to_string(domain),
                 "--var", "hold=60"},
                launch_env(domain)) {
    EXPECT_TRUE(process.wait_for_output("job hold (pid", 60s)) << process.output();
  }
  std::string run;
  Process process;
};

}  // namespace

TEST(Launch, StartsTheServicesByHealthAndPlansRemotely) {
  constexpr int kDomain = 180;
  const std::string run = run_folder("plan", kDomain);
  Process launch({kHelix, "launch", kSystem, "--run-dir", run, "--domain", std::to_string(kDomain),
                  "--timeout", "60"},
                 launch_env(kDomain));
  ASSERT_EQ(launch.wait(90s), 0) << launch.output();
  const std::string out = launch.output();
  // Started in dependency order, each once its predecessor was found ready.
  const auto server_ready = out.find("library-server ready: helix-library-server/kinematic OK");
  const auto smoother_started = out.find("started smoother");
  const auto smoother_ready = out.find("smoother ready: helix-smoother OK");
  const auto job = out.find("job plan (pid");
  ASSERT_NE(server_ready, std::string::npos) << out;
  ASSERT_NE(smoother_ready, std::string::npos) << out;
  EXPECT_LT(server_ready, smoother_started) << out;
  EXPECT_LT(smoother_ready, job) << out;
  EXPECT_NE(out.find("ACCEPTED: mission reference"), std::string::npos) << out;
  EXPECT_NE(out.find("the last job, 'hold', succeeded"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped smoother: exited with status 0"), std::string::npos) << out;
  // The plan that came over DDS is the plan of the file with the same library, to the digit.
  Process local({kHelix, "plan", "--library", run + "/kinematic.helixlib", "--mission",
                 kSource + "/deploy/missions/reference.yaml", "--json"},
                helix::test::isolated_dds_env(kDomain));
  ASSERT_EQ(local.wait(60s), 0) << local.output();
  const std::string remote = read(run + "/plan.json");
  EXPECT_GT(json_number(remote, "total_time"), 100.0) << remote.substr(0, 400);
  EXPECT_EQ(json_number(remote, "total_time"), json_number(local.output(), "total_time"));
  EXPECT_EQ(json_number(remote, "max_load_factor"), json_number(local.output(), "max_load_factor"));
  // Every process's log kept in the run folder.
  EXPECT_NE(read(run + "/logs/smoother.log").find("using library 'kinematic'"), std::string::npos);
  EXPECT_NE(read(run + "/logs/plan.log").find("ACCEPTED"), std::string::npos);
  const auto pids = launched_pids(out);
  EXPECT_EQ(pids.size(), 4u) << out;
  expect_nothing_left(pids);
  fs::remove_all(run);
}

TEST(Launch, AKilledServiceEndsTheLaunchNamingItAndLeavesNothing) {
  HeldLaunch held("kill", 181);
  if (::testing::Test::HasFailure()) return;
  Process& launch = held.process;
  const std::string& run = held.run;
  const auto pids = launched_pids(launch.output());
  ASSERT_EQ(pids.count("smoother"), 1u) << launch.output();
  const int smoother = pids.at("smoother");
  ASSERT_EQ(kill(smoother, SIGKILL), 0);
  EXPECT_EQ(launch.wait(30s), 1) << launch.output();
  const std::string out = launch.output();
  EXPECT_NE(out.find("helix launch: process 'smoother' (helix-smoother, pid " +
                     std::to_string(smoother) + ") killed by signal 9 (SIGKILL)"),
            std::string::npos)
      << out;
  // Its last log lines, from its log in the run folder.
  EXPECT_NE(out.find("last lines of " + run + "/logs/smoother.log:\n"), std::string::npos) << out;
  EXPECT_NE(out.find("for 'lynx-1': accepted"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped library-server: exited with status 0"), std::string::npos) << out;
  expect_nothing_left(
      launched_pids(out));  // the hold job's shell and its background sleep included
  fs::remove_all(run);
}

TEST(Launch, SigintStopsEveryProcess) {
  HeldLaunch held("sigint", 182);
  if (::testing::Test::HasFailure()) return;
  Process& launch = held.process;
  const std::string& run = held.run;
  launch.signal(SIGINT);
  EXPECT_EQ(launch.wait(30s), 128 + SIGINT) << launch.output();
  const std::string out = launch.output();
  EXPECT_NE(out.find("stopped by SIGINT"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped smoother: exited with status 0"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped library-server: exited with status 0"), std::string::npos) << out;
  const auto pids = launched_pids(out);
  EXPECT_EQ(pids.size(), 4u) << out;
  expect_nothing_left(pids);
  fs::remove_all(run);
}

TEST(Launch, ABadSystemFileOrAMissingExecutableStartsNothing) {
  const auto env = launch_env(183);
  Process bad_var({kHelix, "launch", kSystem, "--var", "colour=red", "--run-dir", "/tmp/x"}, env);
  EXPECT_EQ(bad_var.wait(30s), 1) << bad_var.output();
  EXPECT_NE(bad_var.output().find("--var colour: " + kSystem + " has no such variable under vars"),
            std::string::npos)
      << bad_var.output();
  auto no_path = env;
  no_path["PATH"] = "/nonexistent";
  const std::string run =
      fs::temp_directory_path() / ("helix-launch-path-" + std::to_string(getpid()));
  Process missing({kHelix, "launch", kSystem, "--run-dir", run}, no_path);
  EXPECT_EQ(missing.wait(30s), 1) << missing.output();
  EXPECT_NE(missing.output().find("processes[0] 'library-server': 'helix-library-server' not found "
                                  "on PATH (/nonexistent)"),
            std::string::npos)
      << missing.output();
  EXPECT_EQ(missing.output().find("started"), std::string::npos) << missing.output();
  fs::remove_all(run);
}
