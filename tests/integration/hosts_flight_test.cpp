// helix across hosts, each host a network namespace of its own (test_network.hpp): the
// discovery server, the library server, the smoother, the simulator, the estimator and the
// controller each alone in one, the user's tools in a seventh (the ground station), joined only
// by veth links to a bridge. Deployment (2) of docs/deploy.md: Fast DDS's Discovery Server
// (`fastdds discovery`), every participant its client through ROS_DISCOVERY_SERVER, and no route
// for multicast discovery to take instead. 1 % of the packets between the ground station's
// hosts and the vehicle's is dropped and the rest delayed 20 ms (the radio link; NFQUEUE and
// helix_link_delay, since this kernel has no netem). A plan is flown in real time; then the
// controller's host is cut off: the simulator, on the vehicle, catches the lost command stream
// by its 200 ms deadline (not the 5 s participant lease) and holds the last controls; the link
// restored, `helix control track` resumes tracking from the plan's closest point, and a late
// subscriber on the ground station gets the plan. Prints the discovery time, the control loop's
// latency across the namespaces and the cut's detection time.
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
#include "test_network.hpp"

using helix::test::figure;
using helix::test::isolated_dds_env;
using helix::test::Process;
using helix::test::TestNetwork;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

using namespace helix::test::executables;

namespace {

constexpr double kRadioDelayMs = 20.0;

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
    // And 20 ms of delay on it, both ways (what is not dropped), where the delayer was built.
    if (kLinkDelay.empty()) {
      delayed_ = "no delay: helix_link_delay was not built (no libnetfilter_queue)";
    } else {
      for (const auto& [from, to] : {std::pair{&ground, &vehicle}, std::pair{&vehicle, &ground}}) {
        for (const auto& role : *from) {
          for (const auto& peer : *to) {
            ASSERT_TRUE(net_->delay(role, peer, kRadioDelayMs, kLinkDelay)) << net_->error();
          }
        }
      }
      delayed_ = "20 ms delay and ";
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
    // The server itself, not the `fastdds discovery` wrapper: killing the wrapper left its
    // fast-discovery-server child running.
    discovery_ = start("discovery", {helix::test::program("fast-discovery-server"), "-i", "0", "-l",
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
  std::string delayed_;  // what the radio link adds to its 1 % loss
};

TEST_F(SevenHosts, APlanIsFlownAcrossNamespacesAndACutControllerIsCaughtByTheSim) {
  fly(150, 600);  // 30 s of flight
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
  EXPECT_LT(settle_steps, 500.0) << out;  // 10 s of the plan's remaining 18
  // The deadline, not the lease: the sim says so at its first step after 200 ms of silence.
  EXPECT_GE(silent, 0.2) << sim_->output();
  EXPECT_LT(silent, 0.5) << sim_->output();
  // A subscriber on another host joining now, across the lossy link, gets the plan being flown
  // (durable: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per vehicle).
  Process late(net_->in("ground", {kDdsProbe, "read-plan", "--vehicle-id", "lynx-1", "--timeout-ms",
                                   "20000"}),
               env_);
  EXPECT_EQ(late.wait(30s), 0) << late.output();
  EXPECT_NE(late.output().find("plan of lynx-1: request 5 of helix_path_client"), std::string::npos)
      << late.output();
  std::printf(
      "%s1 %% loss between the ground station's hosts and the vehicle's\n"
      "discovery: the controller held the library %.2f s after the services started\n"
      "estimate -> command across namespaces: %s"
      "cut of the controller's link: the sim said \"no ActuatorCommand for %.2f s\" "
      "%.2f s after the cut\nlate joiner on the ground station: %s%s",
      delayed_.c_str(), discovered_, latency_figures().c_str(), silent, noticed,
      late.output().c_str(), out.c_str());
  const std::string delays = net_->delay_report();
  std::printf("%s", delays.c_str());
  EXPECT_EQ(delays.find("helix_link_delay:"), std::string::npos) << delays;
}

}  // namespace
