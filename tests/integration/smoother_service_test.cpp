// helix-smoother over real DDS, fed by helix-library-server: a path request published by a
// separate process comes back as a planned trajectory; a bad request comes back rejected with
// its reason; a mission file sent as a request plans exactly as `helix plan` plans the file.
// Every request is answered (more vehicles than MAX_VEHICLES, 200 requests sent 16 at a time), and
// a vehicle's durable plan is only ever an accepted one.
#include <gtest/gtest.h>

#include <algorithm>

#include <csignal>
#include <filesystem>
#include <optional>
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

constexpr int kDomain = 125;

// The reference mission of section IV-C (deploy/missions/reference.yaml): accelerate 20 -> 30
// m/s, climb 30 m, two 90 degree right turns, descend 30 m, decelerate to 20 m/s.
const std::string kReference = "0,0,0;1500,0,-30;1500,1000,-30;0,1000,0";
const std::string kReferenceSpeeds = "30,30,30";

// The number just before the first `label` in `out`, "... 12 label" (-1 when absent).
double number_before(const std::string& out, const std::string& label) {
  const auto at = out.find(label);
  const auto from = at == std::string::npos || at == 0 ? std::string::npos : out.rfind(' ', at - 1);
  return from == std::string::npos ? -1.0 : figure(out.substr(from, at - from), " ");
}

// A field of helix_path_client's answer line, "name value".
double field(const std::string& out, const std::string& name) { return figure(out, name + " "); }

// A number of `helix plan --json` output, "\"key\": value".
double json_number(const std::string& out, const std::string& key) {
  return figure(out, "\"" + key + "\": ");
}

std::size_t count(const std::string& out, const std::string& what) {
  std::size_t n = 0;
  for (auto at = out.find(what); at != std::string::npos; at = out.find(what, at + 1)) ++n;
  return n;
}

TEST(SmootherService, PlansRequestsAndRejectsBadOnes) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("helix-smoother-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string library = (dir / "kinematic.helixlib").string();
  {
    Process make({kHelix, "library", "kinematic", "--out", library}, isolated_dds_env(kDomain));
    ASSERT_EQ(make.wait(60s), 0) << make.output();
  }
  Process smoother({kSmoother}, isolated_dds_env(kDomain));
  Process server({kLibraryServer, "--library", library, "--vehicle",
                  kSource + "/libcore/vehicle/data/lynx.yaml"},
                 isolated_dds_env(kDomain));
  ASSERT_TRUE(smoother.wait_for_output("using library", 30s))
      << smoother.output() << server.output();

  Process good({kPathClient, "--request-id", "7", "--waypoints", kReference, "--speeds",
                kReferenceSpeeds, "--initial-speed", "20", "--final-speed", "20"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(good.wait(30s), 0) << good.output();
  EXPECT_NE(good.output().find("status ACCEPTED"), std::string::npos)
      << good.output() << smoother.output();
  // Goal samples are continuous: consecutive samples are one sample period of flight apart.
  EXPECT_GT(field(good.output(), "samples"), 1000.0) << good.output();
  EXPECT_LT(field(good.output(), "max_step"), 1.05) << good.output();
  EXPECT_GT(field(good.output(), "max_step"), 0.95) << good.output();

  // Every field of the mission file crosses DDS (hover_time included): the same plan as the
  // CLI's, to the last digit.
  const std::string hover_mission = kSource + "/deploy/missions/hover-ends.yaml";
  Process from_file({kHelix, "plan", "--library", library, "--mission", hover_mission, "--json"},
                    isolated_dds_env(kDomain));
  ASSERT_EQ(from_file.wait(60s), 0) << from_file.output();
  Process from_request({kPathClient, "--request-id", "10", "--mission", hover_mission},
                       isolated_dds_env(kDomain));
  EXPECT_EQ(from_request.wait(30s), 0) << from_request.output();
  ASSERT_NE(from_request.output().find("status ACCEPTED"), std::string::npos)
      << from_request.output() << smoother.output();
  EXPECT_EQ(field(from_request.output(), "hover"), 10.0) << from_request.output();
  EXPECT_EQ(field(from_request.output(), "duration"), json_number(from_file.output(), "total_time"))
      << from_request.output();
  EXPECT_EQ(field(from_request.output(), "max_load_factor"),
            json_number(from_file.output(), "max_load_factor"))
      << from_request.output();
  EXPECT_EQ(field(from_request.output(), "samples"),
            static_cast<double>(count(from_file.output(), "\"load_factor\":")))
      << from_request.output();

  Process unknown_speed(
      {kPathClient, "--request-id", "8", "--waypoints", "0,0,0;500,0,0", "--speeds", "27"},
      isolated_dds_env(kDomain));
  EXPECT_EQ(unknown_speed.wait(30s), 0) << unknown_speed.output();
  EXPECT_NE(unknown_speed.output().find("status REJECTED"), std::string::npos)
      << unknown_speed.output();
  EXPECT_NE(unknown_speed.output().find("27"), std::string::npos) << unknown_speed.output();

  Process one_point({kPathClient, "--request-id", "9", "--waypoints", "0,0,0", "--speeds", ""},
                    isolated_dds_env(kDomain));
  EXPECT_EQ(one_point.wait(30s), 0) << one_point.output();
  EXPECT_NE(one_point.output().find("status REJECTED"), std::string::npos) << one_point.output();

  smoother.terminate();
  server.terminate();
  EXPECT_EQ(smoother.wait(20s), 0) << smoother.output();
  EXPECT_EQ(server.wait(20s), 0) << server.output();
  std::filesystem::remove_all(dir);
}

// A smoother planning on the kinematic library served by helix-library-server, on `domain`.
struct KinematicSmoother {
  explicit KinematicSmoother(int domain, const std::vector<std::string>& smoother_args = {})
      : dir(std::filesystem::temp_directory_path() /
            ("helix-smoother-test-" + std::to_string(getpid()) + "-" + std::to_string(domain))) {
    std::filesystem::create_directories(dir);
    const std::string library = (dir / "kinematic.helixlib").string();
    Process make({kHelix, "library", "kinematic", "--out", library}, isolated_dds_env(domain));
    EXPECT_EQ(make.wait(60s), 0) << make.output();
    std::vector<std::string> argv{kSmoother};
    argv.insert(argv.end(), smoother_args.begin(), smoother_args.end());
    smoother.emplace(argv, isolated_dds_env(domain));
    server.emplace(std::vector<std::string>{kLibraryServer, "--library", library, "--vehicle",
                                            kSource + "/libcore/vehicle/data/lynx.yaml"},
                   isolated_dds_env(domain));
    ready = smoother->wait_for_output("using library", 30s);
  }
  ~KinematicSmoother() {
    smoother->terminate();
    server->terminate();
    EXPECT_EQ(smoother->wait(20s), 0) << smoother->output();
    EXPECT_EQ(server->wait(20s), 0) << server->output();
    std::filesystem::remove_all(dir);
  }
  std::filesystem::path dir;
  std::optional<Process> smoother;
  std::optional<Process> server;
  bool ready = false;
};

const std::string kShortPath = "0,0,0;500,0,0";

// Defect: the eleventh vehicle's plan failed to write (Fast DDS's default of 10 instances) and
// the smoother exited. Now MAX_VEHICLES vehicles hold a plan, the next ones are answered REJECTED
// naming the limit, and the smoother keeps serving.
TEST(SmootherService, MoreVehiclesThanItsLimitAreAnsweredNotFatal) {
  constexpr int kDomain = 127;
  KinematicSmoother rig(kDomain);
  ASSERT_TRUE(rig.ready) << rig.smoother->output() << rig.server->output();
  Process many({kPathClient, "--request-id", "1", "--waypoints", kShortPath, "--speeds", "20",
                "--repeat", "70", "--distinct-vehicles", "1", "--timeout-ms", "60000"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(many.wait(90s), 0) << many.output() << rig.smoother->output();
  EXPECT_NE(many.output().find("replies 70 accepted 64 rejected 6"), std::string::npos)
      << many.output();
  EXPECT_NE(many.output().find("holds the plans of 64 vehicles"), std::string::npos)
      << many.output();
  // Still serving: a vehicle that has a plan gets a new one; the 64th's plan is durable.
  Process again({kPathClient, "--vehicle-id", "lynx-1-3", "--request-id", "100", "--waypoints",
                 kShortPath, "--speeds", "20"},
                isolated_dds_env(kDomain));
  EXPECT_EQ(again.wait(30s), 0) << again.output();
  EXPECT_NE(again.output().find("status ACCEPTED"), std::string::npos) << again.output();
  // A correctness check, not a speed one: the budget is generous for a loaded machine (10 s once
  // ran out under the full suite).
  Process late({kDdsProbe, "read-plan", "--vehicle-id", "lynx-1-64", "--timeout-ms", "30000"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(late.wait(40s), 0) << late.output();
  EXPECT_NE(late.output().find("plan of lynx-1-64: request 64 of helix_path_client"),
            std::string::npos)
      << late.output();
  // The late joiner gets 64 plans of 1251 samples (14 MB). Sent as one burst they overflowed its
  // sockets' receive buffers: 2900-8400 datagrams dropped and repaired by heartbeats; paced by
  // the durable writer's flow controller, 0-101 (idle to 6 busy loops on 2 cores).
  const double dropped = number_before(late.output(), " datagrams dropped");
  EXPECT_GE(dropped, 0.0) << late.output();
  EXPECT_LT(dropped, 1000.0) << late.output();
  std::cout << late.output();
}

// Defects: a rejected request replaced the vehicle's accepted plan for late joiners, and quick
// successive requests overwrote each other's answers. Now 200 requests, sent in the contract's
// window of 16 outstanding, get 200 replies, the vehicle's durable plan is the last accepted one,
// and a rejection leaves it.
TEST(SmootherService, EveryRequestIsAnsweredAndARejectionKeepsThePlan) {
  constexpr int kDomain = 128;
  KinematicSmoother rig(kDomain);
  ASSERT_TRUE(rig.ready) << rig.smoother->output() << rig.server->output();
  Process burst({kPathClient, "--request-id", "1", "--waypoints", kShortPath, "--speeds", "20",
                 "--repeat", "200", "--timeout-ms", "60000"},
                isolated_dds_env(kDomain));
  EXPECT_EQ(burst.wait(90s), 0) << burst.output() << rig.smoother->output();
  EXPECT_NE(burst.output().find("replies 200 accepted 200 rejected 0"), std::string::npos)
      << burst.output();
  Process rejected(
      {kPathClient, "--request-id", "500", "--waypoints", kShortPath, "--speeds", "27"},
      isolated_dds_env(kDomain));
  EXPECT_EQ(rejected.wait(30s), 0) << rejected.output();
  EXPECT_NE(rejected.output().find("status REJECTED"), std::string::npos) << rejected.output();
  Process late({kDdsProbe, "read-plan", "--vehicle-id", "lynx-1", "--timeout-ms", "10000"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(late.wait(40s), 0) << late.output();
  EXPECT_NE(late.output().find("plan of lynx-1: request 200 of helix_path_client"),
            std::string::npos)
      << late.output();
}

// Defect found by fuzzing the contract's types: a sample whose bytes are not a sample (here a
// boolean byte 2) made fastcdr throw out of Fast DDS's take, and the smoother exited on the first
// one any peer sent. The DDS layer now drops it (CheckedType) and the smoother keeps serving.
TEST(SmootherService, AMalformedRequestIsDroppedAndTheNextOneAnswered) {
  constexpr int kDomain = 141;
  KinematicSmoother rig(kDomain);
  ASSERT_TRUE(rig.ready) << rig.smoother->output() << rig.server->output();
  Process malformed({kDdsProbe, "write-malformed", "--vehicle-id", "lynx-1", "--hold-ms", "500"},
                    isolated_dds_env(kDomain));
  EXPECT_EQ(malformed.wait(40s), 0) << malformed.output();
  EXPECT_NE(malformed.output().find("written a malformed PathRequest"), std::string::npos)
      << malformed.output();
  Process good({kPathClient, "--request-id", "2", "--waypoints", kShortPath, "--speeds", "20"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(good.wait(30s), 0) << good.output() << rig.smoother->output();
  EXPECT_NE(good.output().find("status ACCEPTED"), std::string::npos)
      << good.output() << rig.smoother->output();
}  // the rig's destructor checks that the smoother then stops in order, exit status 0

// Defect: TRANSIENT_LOCAL dies with its writer, so after a smoother restart a late subscriber
// got no plan at all. With --plan-store the accepted plan is kept on disk and republished: kill
// -9, restart, and a late joiner gets the last accepted plan; without a store it gets none.
TEST(SmootherService, AStoredPlanOutlivesAKill9) {
  constexpr int kDomain = 186;
  const auto store =
      std::filesystem::temp_directory_path() / ("helix-plan-store-" + std::to_string(getpid()));
  std::filesystem::remove_all(store);
  KinematicSmoother rig(kDomain, {"--plan-store", store.string()});
  ASSERT_TRUE(rig.ready) << rig.smoother->output() << rig.server->output();
  ASSERT_NE(rig.smoother->output().find("republished 0 stored plans"), std::string::npos)
      << rig.smoother->output();
  Process plan({kPathClient, "--vehicle-id", "lynx/7", "--request-id", "7", "--waypoints",
                kShortPath, "--speeds", "20"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(plan.wait(30s), 0) << plan.output();
  ASSERT_NE(plan.output().find("status ACCEPTED"), std::string::npos) << plan.output();
  EXPECT_TRUE(std::filesystem::exists(store / "lynx%2F7.plan"));

  rig.smoother->signal(SIGKILL);
  rig.smoother->wait(10s);
  Process gone({kDdsProbe, "read-plan", "--vehicle-id", "lynx/7", "--timeout-ms", "3000"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(gone.wait(20s), 3) << "the plan outlived its writer without a store?\n"
                               << gone.output();

  rig.smoother.emplace(std::vector<std::string>{kSmoother, "--plan-store", store.string()},
                       isolated_dds_env(kDomain));
  ASSERT_TRUE(rig.smoother->wait_for_output("republished 1 stored plan from", 30s))
      << rig.smoother->output();
  Process late({kDdsProbe, "read-plan", "--vehicle-id", "lynx/7", "--timeout-ms", "10000"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(late.wait(40s), 0) << late.output();
  EXPECT_NE(late.output().find("plan of lynx/7: request 7 of helix_path_client, 1251 samples"),
            std::string::npos)
      << late.output();
  std::filesystem::remove_all(store);
}

// kill -9 of helix-library-server: the smoother keeps its library and plans on; the server
// restarted from its file republishes the same revision, not a new one (domain 173).
TEST(SmootherService, KeepsItsLibraryWhenTheServerDiesAndGetsTheSameRevisionBack) {
  constexpr int kDomain = 173;
  KinematicSmoother rig(kDomain);
  ASSERT_TRUE(rig.ready) << rig.smoother->output() << rig.server->output();
  ASSERT_NE(rig.smoother->output().find("using library 'kinematic' revision 1"), std::string::npos)
      << rig.smoother->output();
  rig.server->signal(SIGKILL);
  rig.server->wait(10s);
  Process plan({kPathClient, "--request-id", "3", "--waypoints", kShortPath, "--speeds", "20"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(plan.wait(30s), 0) << plan.output();
  EXPECT_NE(plan.output().find("status ACCEPTED"), std::string::npos) << plan.output();
  rig.server.emplace(
      std::vector<std::string>{kLibraryServer, "--library",
                               (rig.dir / "kinematic.helixlib").string(), "--vehicle",
                               kSource + "/libcore/vehicle/data/lynx.yaml"},
      isolated_dds_env(kDomain));
  ASSERT_TRUE(rig.server->wait_for_output("serving 'kinematic' revision 1 ", 30s))
      << rig.server->output();
  std::this_thread::sleep_for(1s);  // the smoother takes the republished sample
  EXPECT_EQ(rig.smoother->output().find("revision 2"), std::string::npos) << rig.smoother->output();
  Process again({kPathClient, "--request-id", "4", "--waypoints", kShortPath, "--speeds", "20"},
                isolated_dds_env(kDomain));
  EXPECT_EQ(again.wait(30s), 0) << again.output();
  EXPECT_NE(again.output().find("status ACCEPTED"), std::string::npos) << again.output();
}

// Defect 4: a smoother restarted after kill -9 once waited 98 s for the library. Fast DDS 2.9.1's
// shared-memory transport: a restarted participant takes the dead one's port and was served
// late (1.2-4.3 s) or, about one restart in six, not within 30 s. The default profile is UDP
// only; 12 restarts 0.5 s apart against one live server: each gets the library, the median
// within 1.5 s (over shared memory it was above 1.2 s every time), none later than 10 s.
TEST(SmootherService, ASmootherRestartedAfterKill9GetsTheLibraryEveryTime) {
  constexpr int kDomain = 174;
  KinematicSmoother rig(kDomain);
  ASSERT_TRUE(rig.ready) << rig.smoother->output() << rig.server->output();
  std::vector<double> waits;
  for (int i = 0; i < 12; ++i) {
    rig.smoother->signal(SIGKILL);
    rig.smoother->wait(10s);
    std::this_thread::sleep_for(500ms);
    const auto start = std::chrono::steady_clock::now();
    rig.smoother.emplace(std::vector<std::string>{kSmoother}, isolated_dds_env(kDomain));
    const bool got = rig.smoother->wait_for_output("using library", 10s);
    waits.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    ASSERT_TRUE(got) << "restart " << i << ":\n" << rig.smoother->output();
  }
  std::sort(waits.begin(), waits.end());
  std::printf("library after a restart: min %.2f s, median %.2f s, max %.2f s (12 restarts)\n",
              waits.front(), waits[waits.size() / 2], waits.back());
  EXPECT_LT(waits[waits.size() / 2], 1.5);
}

TEST(SmootherService, RejectsRequestsBeforeAnyLibrary) {
  Process smoother({kSmoother}, isolated_dds_env(126));
  ASSERT_TRUE(smoother.wait_for_output("waiting for a motion library", 30s)) << smoother.output();
  Process client(
      {kPathClient, "--request-id", "1", "--waypoints", "0,0,0;500,0,0", "--speeds", "20"},
      isolated_dds_env(126));
  EXPECT_EQ(client.wait(30s), 0) << client.output();
  EXPECT_NE(client.output().find("status REJECTED reason no motion library received yet"),
            std::string::npos)
      << client.output();
  smoother.terminate();
  EXPECT_EQ(smoother.wait(20s), 0) << smoother.output();
}

}  // namespace
