// helix across hosts, each host a network namespace of its own (test_network.hpp): the
// discovery server, the library server, the smoother, the simulator, the estimator and the
// controller each alone in one, the user's tools in a seventh (the ground station), joined only
// by veth links to a bridge. Deployment (2) of docs/deploy.md: Fast DDS's Discovery Server
// (`fastdds discovery`), every participant its client through ROS_DISCOVERY_SERVER, and no route
// for multicast discovery to take instead. 1 % of the packets between the ground station's
// hosts and the vehicle's is dropped (the radio link). A plan is flown in real time; then the
// controller's host is cut off: the simulator, on the vehicle, catches the lost command stream
// by its 200 ms deadline (not the 5 s participant lease) and holds the last controls; the link
// restored, `helix control track` resumes tracking from the plan's closest point. Prints the
// discovery time, the control loop's latency across the namespaces and the cut's detection time.
// Then each of the three deployments joins a ground station and a vehicle (a library fetched).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "executables.hpp"
#include "process.hpp"
#include "test_network.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using helix::test::TestNetwork;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

using namespace helix::test::executables;

namespace {

double figure(const std::string& out, const std::string& before) {
  const auto at = out.find(before);
  if (at == std::string::npos) return -1.0;
  return std::stod(out.substr(at + before.size()));
}

// Skips the test where network namespaces cannot be made.
#define SKIP_WITHOUT(net)                                                               \
  if (!(net).ok()) {                                                                    \
    GTEST_SKIP() << "cannot make network namespaces here (needs root and `ip netns`): " \
                 << (net).error();                                                      \
  }

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The whole system as seven hosts on the Discovery Server, 1 % loss on the radio link, up to the
// plan being tracked: a
// trims-only library and its gains, the services started, a plan of `north_m` m north at 20 m/s
// (one level_20 trim), the probes (tracking against the plan, from the ground station; the loop's
// latency over its first 8 s, on the vehicle's host) and the sim in real time.
class SevenHosts : public ::testing::Test {
 protected:
  void fly(int subnet, int north_m) {
    net_ = std::make_unique<TestNetwork>(
        subnet,
        std::vector<std::string>{"discovery", "library", "smoother", "sim", "estimator",
                                 "controller", "ground"},
        /*multicast=*/false);
    if (!net_->ok()) {
      GTEST_SKIP() << "cannot make network namespaces here (needs root and `ip netns`): "
                   << net_->error();
    }
    // The radio link: 1 % of what crosses between the ground side (discovery server, library
    // server, smoother, tools) and the vehicle side (sim, estimator, controller) is dropped, both
    // ways; the vehicle's own links are clean (the loop stays on board, docs/deploy.md).
    const std::vector<std::string> ground{"discovery", "library", "smoother", "ground"};
    const std::vector<std::string> vehicle{"sim", "estimator", "controller"};
    for (const auto& [from, to] : {std::pair{&ground, &vehicle}, std::pair{&vehicle, &ground}}) {
      for (const auto& role : *from) {
        for (const auto& peer : *to) {
          if (!net_->lose(role, peer, 0.01)) {
            GTEST_SKIP() << "cannot drop packets here (iptables-legacy, statistic match): "
                         << net_->error();
          }
        }
      }
    }
    dir_ = std::filesystem::temp_directory_path() /
           ("helix-hosts-test-" + std::to_string(getpid()) + "-" + std::to_string(subnet));
    std::filesystem::create_directories(dir_);
    const std::string library = (dir_ / "trims.helixlib").string();
    const std::string gains = (dir_ / "trims.gains.yaml").string();
    {
      const std::map<std::string, std::string> files_only;
      Process build({kHelix, "library", "build", "--definition",
                     kSource + "/tests/integration/data/trims-only.yaml", "--out", library},
                    files_only);
      ASSERT_EQ(build.wait(60s), 0) << build.output();
      Process design({kHelix, "controller", "gains", "--library", library, "--out", gains},
                     files_only);
      ASSERT_EQ(design.wait(60s), 0) << design.output();
    }
    env_ = isolated_dds_env(subnet);
    env_["ROS_DISCOVERY_SERVER"] = net_->address("discovery") + ":11811";
    discovery_ = start("discovery", {helix::test::program("fastdds"), "discovery", "-i", "0", "-l",
                                     net_->address("discovery"), "-p", "11811"});
    ASSERT_TRUE(discovery_->wait_for_output("Server is running", 20s)) << discovery_->output();
    const auto started = Clock::now();
    server_ = start("library", {kLibraryServer, "--library", library, "--vehicle",
                                kSource + "/libcore/vehicle/data/lynx.yaml"});
    smoother_ = start("smoother", {kSmoother});
    estimator_ = start("estimator", {kEstimator});
    controller_ = start("controller", {kController, "--gains", gains, "--engage", "tracking"});
    ASSERT_TRUE(controller_->wait_for_output("using library", 30s))
        << controller_->output() << server_->output();
    discovered_ = seconds_since(started);
    ASSERT_TRUE(smoother_->wait_for_output("using library", 30s)) << smoother_->output();

    Process client(net_->in("ground", {kPathClient, "--request-id", "5", "--waypoints",
                                       "0,0,-50;" + std::to_string(north_m) + ",0,-50", "--speeds",
                                       "20", "--initial-speed", "20", "--final-speed", "20"}),
                   env_);
    ASSERT_EQ(client.wait(30s), 0) << client.output();
    ASSERT_NE(client.output().find("status ACCEPTED"), std::string::npos) << client.output();
    ASSERT_TRUE(controller_->wait_for_output("plan 5:", 10s)) << controller_->output();
    probe_ = start("ground", {kControllerProbe, "lynx-1", "150"});
    latency_ = start("sim", {kLoopLatencyProbe, "lynx-1", "8"});
    ASSERT_TRUE(probe_->wait_for_output("probe ready", 10s)) << probe_->output();
    ASSERT_TRUE(latency_->wait_for_output("latency probe ready", 10s)) << latency_->output();
    sim_ = start("sim", {kSim, "--speed", "20", "--altitude", "50", "--duration", "120", "--run-id",
                         "hosts-test"});
    ASSERT_TRUE(probe_->wait_for_output("tracking from goal sample", 30s)) << everything();
    EXPECT_EQ(latency_->wait(30s), 0) << latency_->output();
  }

  void TearDown() override {
    for (auto* p : {&probe_, &sim_, &controller_}) {
      if (*p) (*p)->terminate();
    }
    if (sim_) {
      EXPECT_EQ(sim_->wait(20s), 0) << sim_->output();
    }
    if (controller_) {
      EXPECT_EQ(controller_->wait(20s), 0) << controller_->output();
    }
    probe_.reset();
    latency_.reset();
    sim_.reset();
    controller_.reset();
    estimator_.reset();
    smoother_.reset();
    server_.reset();
    discovery_.reset();
    net_.reset();  // after every process in it
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }

  std::unique_ptr<Process> start(const std::string& role, std::vector<std::string> argv) {
    return std::make_unique<Process>(net_->in(role, std::move(argv)), env_);
  }

  std::string everything() const {
    std::string all = probe_ ? probe_->output() : "";
    for (const auto& [name, p] : {std::pair{"controller", &controller_},
                                  {"sim", &sim_},
                                  {"estimator", &estimator_},
                                  {"latency", &latency_}}) {
      if (*p) all += std::string("\n--- ") + name + "\n" + (*p)->output();
    }
    return all;
  }

  std::string latency_figures() const {
    const std::string out = latency_->output();
    const auto at = out.find("latency p50");
    return at == std::string::npos ? out : out.substr(at);
  }

  std::unique_ptr<TestNetwork> net_;
  std::filesystem::path dir_;
  std::map<std::string, std::string> env_;
  std::unique_ptr<Process> discovery_, server_, smoother_, estimator_, controller_, probe_,
      latency_, sim_;
  double discovered_ = -1.0;
};

TEST_F(SevenHosts, APlanIsFlownAcrossNamespacesAndACutControllerIsCaughtByTheSim) {
  fly(150, 800);  // 40 s of flight
  if (IsSkipped() || HasFatalFailure()) return;
  // The controller's host cut off after about 10 s of flight (8 s of the latency probe, 2 more):
  // the sim's command stream goes silent.
  std::this_thread::sleep_for(2s);
  const std::size_t sim_said = sim_->output().size();
  ASSERT_TRUE(net_->cut("controller")) << net_->error();
  const auto cut = Clock::now();
  ASSERT_TRUE(sim_->wait_for_output("command stream lost", 10s, sim_said)) << sim_->output();
  const double noticed = seconds_since(cut);
  const double silent = figure(sim_->output().substr(sim_said), "no ActuatorCommand for ");
  std::this_thread::sleep_for(2s);
  ASSERT_TRUE(net_->restore("controller")) << net_->error();
  ASSERT_TRUE(controller_->wait_for_output("FAILSAFE", 10s)) << controller_->output();
  Process track(net_->in("ground", {kHelix, "control", "track", "--vehicle-id", "lynx-1"}), env_);
  EXPECT_EQ(track.wait(30s), 0) << track.output() << controller_->output();
  EXPECT_TRUE(probe_->wait_for_output("trajectory complete", 90s)) << everything();

  const std::string out = probe_->output();
  // The last period of tracking (after the cut) starts from the plan's closest point, not its
  // start, and comes within 3 m of the plan for good.
  const auto from = out.rfind("tracking from goal sample ");
  ASSERT_NE(from, std::string::npos) << out;
  EXPECT_GT(figure(out.substr(from), "(goal t "), 10.0) << out;
  const auto steps = out.rfind("tracking steps ");
  ASSERT_NE(steps, std::string::npos) << out;
  EXPECT_LT(figure(out.substr(steps), "at the start, max "), 5.0) << out;
  const double settle_steps = figure(out.substr(steps), " m from ");
  EXPECT_GE(settle_steps, 0.0) << out;
  EXPECT_LT(settle_steps, 1000.0) << out;  // 20 s of the plan's remaining 28
  // The deadline, not the lease: the sim says so at its first step after 200 ms of silence.
  EXPECT_GE(silent, 0.2) << sim_->output();
  EXPECT_LT(silent, 0.5) << sim_->output();
  std::printf(
      "1 %% loss between the ground station's hosts and the vehicle's\n"
      "discovery: the controller held the library %.2f s after the services started\n"
      "estimate -> command across namespaces: %s"
      "cut of the controller's link: the sim said \"no ActuatorCommand for %.2f s\" "
      "%.2f s after the cut\n%s",
      discovered_, latency_figures().c_str(), silent, noticed, out.c_str());
}

// A library server on the ground station and `helix library fetch` on the vehicle, in
// namespaces of their own, under one deployment's environment.
void expect_fetch_across(TestNetwork& net, std::map<std::string, std::string> ground_env,
                         std::map<std::string, std::string> vehicle_env, const std::string& what) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("helix-hosts-fetch-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string library = (dir / "kinematic.helixlib").string();
  Process make({kHelix, "library", "kinematic", "--out", library}, {});
  ASSERT_EQ(make.wait(60s), 0) << make.output();
  Process server(net.in("ground", {kLibraryServer, "--library", library, "--vehicle",
                                   kSource + "/libcore/vehicle/data/lynx.yaml"}),
                 ground_env);
  const auto start = Clock::now();
  Process fetch(net.in("vehicle", {kHelix, "library", "fetch", "--timeout", "20", "--out",
                                   (dir / "fetched.helixlib").string()}),
                vehicle_env);
  EXPECT_EQ(fetch.wait(40s), 0) << what << "\n" << fetch.output() << server.output();
  EXPECT_NE(fetch.output().find("fetched 'kinematic' revision 1"), std::string::npos)
      << what << "\n"
      << fetch.output();
  std::printf("%s: the vehicle fetched the ground station's library in %.2f s\n", what.c_str(),
              seconds_since(start));
  server.terminate();
  EXPECT_EQ(server.wait(20s), 0) << server.output();
  std::filesystem::remove_all(dir);
}

// Deployment 1: simple discovery, multicast on the LAN, nothing configured but the domain.
TEST(Hosts, DeploymentOneSimpleDiscoveryOnALan) {
  TestNetwork net(151, {"ground", "vehicle"}, /*multicast=*/true);
  SKIP_WITHOUT(net);
  const auto env = isolated_dds_env(151);
  expect_fetch_across(net, env, env, "simple discovery");
}

// Deployment 2: the Discovery Server on a host of its own; no multicast route at all.
TEST(Hosts, DeploymentTwoDiscoveryServer) {
  TestNetwork net(152, {"ground", "vehicle", "discovery"}, /*multicast=*/false);
  SKIP_WITHOUT(net);
  auto env = isolated_dds_env(152);
  env["ROS_DISCOVERY_SERVER"] = net.address("discovery") + ":11811";
  Process discovery(net.in("discovery", {helix::test::program("fastdds"), "discovery", "-i", "0",
                                         "-l", net.address("discovery"), "-p", "11811"}),
                    env);
  ASSERT_TRUE(discovery.wait_for_output("Server is running", 20s)) << discovery.output();
  expect_fetch_across(net, env, env, "discovery server");
  // Control: without the server's address (and no multicast) the two never meet.
  Process alone(
      net.in("vehicle", {kHelix, "library", "fetch", "--timeout", "3", "--out",
                         std::filesystem::temp_directory_path() / "helix-never.helixlib"}),
      isolated_dds_env(152));
  EXPECT_NE(alone.wait(20s), 0) << alone.output();
}

// Deployment 3: static unicast peers, deploy/hosts/static-peers.xml with its example addresses
// replaced by the namespaces', each host its own profile; no multicast route at all.
TEST(Hosts, DeploymentThreeStaticPeers) {
  TestNetwork net(153, {"ground", "vehicle"}, /*multicast=*/false);
  SKIP_WITHOUT(net);
  const auto site = std::filesystem::temp_directory_path() /
                    ("helix-static-peers-" + std::to_string(getpid()) + ".xml");
  {
    std::ifstream in(kSource + "/deploy/hosts/static-peers.xml");
    std::stringstream text;
    text << in.rdbuf();
    std::string xml = text.str();
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"10.0.0.1", net.address("ground")},
          {"10.0.0.2", net.address("vehicle")}}) {
      for (auto at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) {
        xml.replace(at, from.size(), to);
      }
    }
    std::ofstream(site) << xml;
  }
  auto ground = isolated_dds_env(153);
  ground["SKIP_DEFAULT_XML_FILE"] = "";
  ground["FASTRTPS_DEFAULT_PROFILES_FILE"] = site.string();
  auto vehicle = ground;
  ground["HELIX_PARTICIPANT_PROFILE"] = "helix.participant.ground";
  vehicle["HELIX_PARTICIPANT_PROFILE"] = "helix.participant.vehicle";
  expect_fetch_across(net, ground, vehicle, "static peers");
  std::filesystem::remove(site);
}

}  // namespace
